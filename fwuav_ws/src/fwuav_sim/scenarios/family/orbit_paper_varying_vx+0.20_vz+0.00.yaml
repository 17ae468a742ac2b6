# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [0.2, 0.0, 0.0] m/s NED); J = 0.078510
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: 0.13207017088599876
  right:
    phi_m: 0.6087097092275336
    phi_K: 0.6871552763236337
    phi_0: -0.027567225559554175
    theta_m: 0.6981317007977318
    theta_C: 2.869274324158439
    theta_0: 0.10339302534826716
    theta_a: 0.21496663438986438
    psi_m: 2.5759558671825617e-17
    psi_a: 2.7130188889584117
    psi_0: -0.08726646259971646
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.26179938779914935
    theta_A_0: 0.3246312424254623
    theta_A_a: 2.104299281111942
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.7853981633974483
  x_dot:
  - 0.03064227734636018
  - 0.0
  - -0.09125914621002357
  Omega:
  - 0.0
  - -4.274857743878304
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.07850976665102072
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 3.5314275495718985e-16
    x_dot_mps: 7.622268385610709e-15
    max_scaled_violation: 5.578870698741412e-16
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 3.5314275495718985e-16
    - 2.2120003190663447e-08
    - 2.025333766159795e-08
    x_dot_mps:
    - 7.622268385610709e-15
    - 2.0849340109063714e-07
    - 2.1438182681370278e-07
    Omega_radps:
    - 1.5543132245222682e-13
    - 1.5280850478305297e-06
    - 1.4691409067069117e-06
    J:
    - 0.07850976665102072
    - 0.07853919884924979
    - 0.07853940193614219
    J_change: 0.00037747259208141954
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 82
    wall_s: 5.55
    message: Optimization terminated successfully
    continuation_from: hover_abdomen
    steps: 1
    step_mps: 0.05
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - 0.2
  - 0.0
  - 0.0
  displacement_per_period_m:
  - 0.017010362411166064
  - 0.0
  - 0.0
  floquet_multipliers:
    modulus:
    - 8.253866704911538
    - 1.1949972956125114
    - 1.1949972956125114
    - 1.0000000001590654
    - 1.0
    - 0.999999999999916
    - 0.9999999999992654
    - 0.8958626397318712
    - 0.8958626397318712
    - 0.5825574054755654
    - 0.10332281957387755
    - 0.03297875637742529
    real:
    - 8.253866704911538
    - 0.763955917461494
    - 0.763955917461494
    - 1.0000000001590654
    - 1.0
    - 0.999999999999916
    - 0.9999999999992654
    - 0.8534969684957809
    - 0.8534969684957809
    - 0.5825574054755654
    - 0.10332281957387755
    - 0.03297875637742529
    imag:
    - 0.0
    - 0.9189069009952984
    - -0.9189069009952984
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.2722366507946136
    - -0.2722366507946136
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 8.253866704911538
  power:
    mean_W: 0.004603665096549002
    mean_positive_W: 0.006129820514168021
    mean_positive_W_per_kg: 19.908478448093604
    mean_W_by_joint:
      right_wing: 0.0023505773543823637
      left_wing: 0.0023505773543823637
      abdomen: -9.748961221572559e-05
  active_bounds:
  - theta_m (upper)
  - psi_m (lower)
  - psi_0 (lower)
  - theta_A_m (upper)
  - theta_B (upper)
mean_velocity:
- 0.2
- 0.0
- 0.0
