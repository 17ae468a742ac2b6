# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [0.8, 0.0, 0.0] m/s NED); J = 0.145083
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: 0.008172756267914399
  right:
    phi_m: 0.5615121370542506
    phi_K: 0.9242465006082071
    phi_0: -0.17720247816578294
    theta_m: 0.6719797068497153
    theta_C: 1.4560515312703601
    theta_0: 0.04418504892612468
    theta_a: 0.3949398632923888
    psi_m: 3.086892547839241e-14
    psi_a: 2.816742253458019
    psi_0: -0.08726646258467531
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.26179938779837114
    theta_A_0: 0.20943951023969884
    theta_A_a: 3.0953525932325685
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.3748388244912444
  x_dot:
  - 0.7287292794188444
  - 0.0
  - -0.2560928819867856
  Omega:
  - 0.0
  - -2.1053934152258025
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.14508345828969543
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 7.35171163907413e-14
    x_dot_mps: 1.1510096655479792e-12
    max_scaled_violation: 1.0634826352884376e-13
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 7.35171163907413e-14
    - 2.5778083446511715e-07
    - 1.3806660102165447e-07
    x_dot_mps:
    - 1.1510096655479792e-12
    - 4.691527212527926e-06
    - 1.7689236099686805e-06
    Omega_radps:
    - 1.5245584896081427e-12
    - 5.859366809968236e-05
    - 4.978149227508055e-06
    J:
    - 0.14508345828969543
    - 0.1451154115151225
    - 0.1451155604618261
    J_change: 0.00022126693497046974
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 109
    wall_s: 12.13
    message: Optimization terminated successfully
    continuation_from: hover_abdomen
    steps: 1
    step_mps: 0.05
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - 0.8
  - 0.0
  - 0.0
  displacement_per_period_m:
  - 0.06804144964466426
  - 0.0
  - 0.0
  floquet_multipliers:
    modulus:
    - 2.7152924559621274
    - 1.6085968421984722
    - 1.6085968421984722
    - 1.0000000000001328
    - 1.0
    - 0.9999999999940612
    - 0.9994964546157566
    - 0.9129330038253857
    - 0.9129330038253857
    - 0.4408661627665799
    - 0.07190953078519391
    - 0.06032966391151086
    real:
    - 2.7152924559621274
    - 0.8771395160738193
    - 0.8771395160738193
    - 1.0000000000001328
    - 1.0
    - 0.9999999999940612
    - 0.9994964546157566
    - 0.546898999569716
    - 0.546898999569716
    - 0.4408661627665799
    - 0.07190953078519391
    - 0.06032966391151086
    imag:
    - 0.0
    - 1.3484102009673031
    - -1.3484102009673031
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - -0.7309912131778914
    - 0.7309912131778914
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 2.7152924559621274
  power:
    mean_W: 0.003986968133044407
    mean_positive_W: 0.004642589597345849
    mean_positive_W_per_kg: 15.078238380467193
    mean_W_by_joint:
      right_wing: 0.0019086278178630518
      left_wing: 0.0019086278178630518
      abdomen: 0.00016971249731830273
  active_bounds:
  - psi_m (lower)
  - psi_0 (lower)
  - theta_A_m (upper)
  - theta_A_0 (lower)
mean_velocity:
- 0.8
- 0.0
- 0.0
