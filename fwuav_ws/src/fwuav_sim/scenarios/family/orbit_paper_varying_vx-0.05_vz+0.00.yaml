# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [-0.05, 0.0, 0.0] m/s NED); J = 0.066506
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: 0.09338444151643545
  right:
    phi_m: 0.6775620048235917
    phi_K: 0.8550825464772038
    phi_0: -0.14036990705410202
    theta_m: 0.6981317007977318
    theta_C: 2.999999999942448
    theta_0: 0.38119035828660525
    theta_a: 0.2668189713919189
    psi_m: 0.0
    psi_a: 2.713001018504307
    psi_0: -0.039715794193924944
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.2617993877991494
    theta_A_0: 0.23740177455613704
    theta_A_a: 2.1459987947421184
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.7853981633032204
  x_dot:
  - -0.26696035059123974
  - 0.0
  - -0.012979426783414337
  Omega:
  - 0.0
  - -2.2656704143101654
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.06650598709385244
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 3.473045727160903e-13
    x_dot_mps: 1.1622079206263256e-11
    max_scaled_violation: 9.368547604360344e-13
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 3.473045727160903e-13
    - 2.681578053996746e-07
    - 2.7697029656867045e-08
    x_dot_mps:
    - 1.1622079206263256e-11
    - 6.381869670618165e-06
    - 1.2738930065460244e-06
    Omega_radps:
    - 4.677689346981273e-10
    - 0.0005545011666909794
    - 0.00014088875596351969
    J:
    - 0.06650598709385244
    - 0.06653382294859472
    - 0.06653613950253688
    J_change: 0.00045337886109243536
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 300
    wall_s: 38.38
    message: Iteration limit reached
    continuation_from: hover_abdomen
    steps: 1
    step_mps: 0.1
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - -0.05
  - 0.0
  - 0.0
  displacement_per_period_m:
  - -0.004252590602791516
  - 0.0
  - 0.0
  floquet_multipliers:
    modulus:
    - 90.11707631535833
    - 7.949063525894034
    - 1.1195336543659768
    - 1.1195336543659768
    - 1.0000000000001328
    - 1.0000000000001323
    - 1.0
    - 0.9055865167997221
    - 0.5272997932519806
    - 0.32908581615511395
    - 0.06957890652789046
    - 0.010799967853098873
    real:
    - 90.11707631535833
    - 7.949063525894034
    - 0.8633309616372107
    - 0.8633309616372107
    - 1.0000000000001328
    - 1.0000000000001323
    - 1.0
    - 0.9055865167997221
    - -0.5272997932519806
    - 0.32908581615511395
    - 0.06957890652789046
    - 0.010799967853098873
    imag:
    - 0.0
    - 0.0
    - 0.7127518880624641
    - -0.7127518880624641
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 90.11707631535833
  power:
    mean_W: 0.00522111581697664
    mean_positive_W: 0.0071633247223580965
    mean_positive_W_per_kg: 23.26510140421597
    mean_W_by_joint:
      right_wing: 0.0026476832478603426
      left_wing: 0.0026476832478603426
      abdomen: -7.425067874404525e-05
  active_bounds:
  - theta_m (upper)
  - theta_C (upper)
  - psi_m (lower)
  - theta_A_m (upper)
  - theta_B (upper)
mean_velocity:
- -0.05
- 0.0
- 0.0
