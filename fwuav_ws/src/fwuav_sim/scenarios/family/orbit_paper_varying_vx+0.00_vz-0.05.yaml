# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [0.0, 0.0, -0.05] m/s NED); J = 0.073051
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: 0.09338444151189328
  right:
    phi_m: 0.690849607986246
    phi_K: 0.8575001919793499
    phi_0: -0.14708373876610487
    theta_m: 0.6981317007917988
    theta_C: 2.8406548647755727
    theta_0: 0.37956695067000884
    theta_a: 0.2616017165739863
    psi_m: 3.8780060790258455e-13
    psi_a: 2.7130070565505204
    psi_0: -0.03971579418365051
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.2617993877880712
    theta_A_0: 0.23740177457065198
    theta_A_a: 2.1459987946949455
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.7490060084453027
  x_dot:
  - -0.21466335826078295
  - 0.0
  - -0.08319662930443608
  Omega:
  - 0.0
  - -2.262810586412036
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.07305077649769438
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 1.1673859284634325e-11
    x_dot_mps: 2.5370432745482907e-10
    max_scaled_violation: 2.18208136004705e-11
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 1.1673859284634325e-11
    - 1.3745304754774433e-07
    - 7.449138886689154e-08
    x_dot_mps:
    - 2.5370432745482907e-10
    - 4.269451726247586e-06
    - 1.6449402444834839e-06
    Omega_radps:
    - 2.1820813600470504e-08
    - 5.054844672747194e-05
    - 0.00028634174810715507
    J:
    - 0.07305077649769438
    - 0.07310341229618879
    - 0.07310488618748368
    J_change: 0.0007407134103632637
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 300
    wall_s: 39.25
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
  - -0.05
  displacement_per_period_m:
  - 0.0
  - 0.0
  - -0.004252590602791516
  floquet_multipliers:
    modulus:
    - 52.50041814955758
    - 2.714419331385888
    - 2.714419331385888
    - 1.204192789168914
    - 1.204192789168914
    - 1.0
    - 0.9999999999996991
    - 0.9999999999992654
    - 0.8866927668442617
    - 0.34879857315980606
    - 0.08645880234795245
    - 0.015545158038210256
    real:
    - -52.50041814955758
    - -2.3030401362095843
    - -2.3030401362095843
    - 0.922702151819908
    - 0.922702151819908
    - 1.0
    - 0.9999999999996991
    - 0.9999999999992654
    - 0.8866927668442617
    - 0.34879857315980606
    - 0.08645880234795245
    - 0.015545158038210256
    imag:
    - 0.0
    - 1.4366900979714279
    - -1.4366900979714279
    - 0.7737577221025455
    - -0.7737577221025455
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 52.50041814955758
  power:
    mean_W: 0.005451366574936616
    mean_positive_W: 0.007237024369472608
    mean_positive_W_per_kg: 23.50446368779671
    mean_W_by_joint:
      right_wing: 0.002762416098092104
      left_wing: 0.002762416098092104
      abdomen: -7.34656212475927e-05
  active_bounds:
  - theta_m (upper)
  - psi_m (lower)
  - theta_A_m (upper)
mean_velocity:
- 0.0
- 0.0
- -0.05
