# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [0.05, 0.0, 0.0] m/s NED); J = 0.067232
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: 0.0933844415164299
  right:
    phi_m: 0.6714704554734718
    phi_K: 0.8543606745002763
    phi_0: -0.17268091728319526
    theta_m: 0.6981317007977317
    theta_C: 2.844172019010159
    theta_0: 0.37956695064977963
    theta_a: 0.2561679351779299
    psi_m: 0.0
    psi_a: 2.7130184947892544
    psi_0: -0.03971579419392493
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.2617993877991494
    theta_A_0: 0.23740177455477854
    theta_A_a: 2.1459987946639374
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.6740373887257387
  x_dot:
  - -0.15021534073933535
  - 0.0
  - -0.06260354118640316
  Omega:
  - 0.0
  - -2.2782479033695413
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.06723165167427618
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 5.860474793197819e-14
    x_dot_mps: 1.5759101798132929e-12
    max_scaled_violation: 1.5563939026463913e-13
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 5.860474793197819e-14
    - 3.0969810745091434e-06
    - 4.51642467859109e-06
    x_dot_mps:
    - 1.5759101798132929e-12
    - 0.00010847738187448699
    - 0.00015541187618934446
    Omega_radps:
    - 1.5299317373954737e-11
    - 0.003314373665153525
    - 0.0050919979152963535
    J:
    - 0.06723165167427618
    - 0.06728003966274898
    - 0.06728065063536141
    J_change: 0.0007288079329453904
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 38
    wall_s: 4.31
    message: Optimization terminated successfully
    continuation_from: hover_abdomen
    steps: 1
    step_mps: 0.05
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - 0.05
  - 0.0
  - 0.0
  displacement_per_period_m:
  - 0.004252590602791516
  - 0.0
  - 0.0
  floquet_multipliers:
    modulus:
    - 12.1436667912611
    - 1.2516686700181898
    - 1.2516686700181898
    - 1.1281372018515552
    - 1.0000000000427218
    - 1.000000000000143
    - 1.0000000000001328
    - 1.0
    - 0.6868258747618388
    - 0.5833609778308458
    - 0.08855007655799181
    - 0.006270008955415656
    real:
    - 12.1436667912611
    - 0.6548587557827801
    - 0.6548587557827801
    - 1.1281372018515552
    - 1.0000000000427218
    - 1.000000000000143
    - 1.0000000000001328
    - 1.0
    - 0.6868258747618388
    - 0.5833609778308458
    - 0.08855007655799181
    - 0.006270008955415656
    imag:
    - 0.0
    - 1.06669324057094
    - -1.06669324057094
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 12.1436667912611
  power:
    mean_W: 0.0052438514646946655
    mean_positive_W: 0.006987932590919285
    mean_positive_W_per_kg: 22.695461483985987
    mean_W_by_joint:
      right_wing: 0.0026548607359683
      left_wing: 0.0026548607359683
      abdomen: -6.587000724193443e-05
  active_bounds:
  - theta_m (upper)
  - psi_m (lower)
  - theta_A_m (upper)
mean_velocity:
- 0.05
- 0.0
- 0.0
