# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [0.0, 0.0, 0.1] m/s NED); J = 0.063796
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: 0.08856691796695008
  right:
    phi_m: 0.6267846539102118
    phi_K: 0.7846876574196642
    phi_0: -0.16448177904324077
    theta_m: 0.6981316453480537
    theta_C: 2.9991178397562166
    theta_0: 0.3694296555682274
    theta_a: 0.2358049871216335
    psi_m: 0.0
    psi_a: 2.712529041624144
    psi_0: -0.057169086708456204
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.2617993877889029
    theta_A_0: 0.20943951023931953
    theta_A_a: 1.6246791301000878
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.6314294430155701
  x_dot:
  - -0.18810382621515298
  - 0.0
  - 0.04494763241553198
  Omega:
  - 0.0
  - -3.2759350963278235
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.06379639393068885
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 1.9240872567671503e-11
    x_dot_mps: 6.544624688024979e-10
    max_scaled_violation: 4.6871255487968005e-11
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 1.9240872567671503e-11
    - 2.1838697233390376e-06
    - 1.2307269459674134e-06
    x_dot_mps:
    - 6.544624688024979e-10
    - 7.29303607291362e-05
    - 3.9420018751821424e-05
    Omega_radps:
    - 2.8933766493821635e-08
    - 0.002722312225968082
    - 0.0016888526540874693
    J:
    - 0.06379639393068885
    - 0.06380641166975379
    - 0.06380966657334694
    J_change: 0.0002080469104963536
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 300
    wall_s: 27.32
    message: Iteration limit reached
    continuation_from: hover_abdomen
    steps: 1
    step_mps: 0.05
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - 0.0
  - 0.0
  - 0.1
  displacement_per_period_m:
  - 0.0
  - 0.0
  - 0.008505181205583032
  floquet_multipliers:
    modulus:
    - 703.1448224931065
    - 53.800767089402164
    - 1.0927708072163316
    - 1.0927708072163316
    - 1.0000000000001328
    - 1.0
    - 0.999999999999916
    - 0.9390103786025796
    - 0.891930335846789
    - 0.3083925026945662
    - 0.13127592790097076
    - 0.005774891919862436
    real:
    - 703.1448224931065
    - 53.800767089402164
    - 0.9690963239161323
    - 0.9690963239161323
    - 1.0000000000001328
    - 1.0
    - 0.999999999999916
    - -0.9390103786025796
    - 0.891930335846789
    - 0.3083925026945662
    - 0.13127592790097076
    - 0.005774891919862436
    imag:
    - 0.0
    - 0.0
    - 0.5049755955256368
    - -0.5049755955256368
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 703.1448224931065
  power:
    mean_W: 0.004764511199393497
    mean_positive_W: 0.00657289386588273
    mean_positive_W_per_kg: 21.34749550465323
    mean_W_by_joint:
      right_wing: 0.0024720959273003464
      left_wing: 0.0024720959273003464
      abdomen: -0.0001796806552071955
  active_bounds:
  - theta_m (upper)
  - psi_m (lower)
  - theta_A_m (upper)
  - theta_A_0 (lower)
mean_velocity:
- 0.0
- 0.0
- 0.1
