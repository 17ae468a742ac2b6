# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [0.45, 0.0, 0.0] m/s NED); J = 0.102242
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: -0.27375693618059893
  right:
    phi_m: 0.5974182633777201
    phi_K: 0.8646210867875744
    phi_0: 0.023449413882762445
    theta_m: 0.6981317007977318
    theta_C: 1.4476332918479815
    theta_0: 0.16489570544071422
    theta_a: 0.5052945380007895
    psi_m: 4.216469823173384e-18
    psi_a: 2.7130188889584117
    psi_0: -0.08726646259971647
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.2617993877991494
    theta_A_0: 0.2891131135129558
    theta_A_a: 2.7431436871049955
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.7853981633974483
  x_dot:
  - 0.31466439381476613
  - 0.0
  - -0.20620931412356253
  Omega:
  - 0.0
  - -0.41782801426720567
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.10224161044081018
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 1.6338771349574288e-14
    x_dot_mps: 5.57406376520873e-13
    max_scaled_violation: 5.557221349761221e-14
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 1.634568471935008e-14
    - 2.9353743446044652e-08
    - 3.6424831469559387e-09
    x_dot_mps:
    - 5.57406376520873e-13
    - 3.057085114195773e-07
    - 4.4855632014200464e-08
    Omega_radps:
    - 3.0555559047285764e-12
    - 3.071087408712536e-06
    - 4.517839945317181e-06
    J:
    - 0.10224161044081018
    - 0.10228065335852576
    - 0.10228068144275454
    J_change: 0.0003821438431565199
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 110
    wall_s: 13.96
    message: Optimization terminated successfully
    continuation_from: hover_abdomen
    steps: 1
    step_mps: 0.05
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - 0.45
  - 0.0
  - 0.0
  displacement_per_period_m:
  - 0.03827331542512365
  - 0.0
  - 0.0
  floquet_multipliers:
    modulus:
    - 5.22416399539272
    - 1.2512054286142478
    - 1.2512054286142478
    - 1.0000000000307419
    - 1.000000000001
    - 1.0000000000001328
    - 1.0
    - 0.8620551538303717
    - 0.8620551538303717
    - 0.6314034646436336
    - 0.08802418290897936
    - 0.03351780840843075
    real:
    - 5.22416399539272
    - 0.9132969952877085
    - 0.9132969952877085
    - 1.0000000000307419
    - 1.000000000001
    - 1.0000000000001328
    - 1.0
    - 0.7179115811473871
    - 0.7179115811473871
    - 0.6314034646436336
    - 0.08802418290897936
    - 0.03351780840843075
    imag:
    - 0.0
    - 0.855221388292065
    - -0.855221388292065
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.477223270492926
    - -0.477223270492926
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 5.22416399539272
  power:
    mean_W: 0.004704424781927493
    mean_positive_W: 0.005572416397627988
    mean_positive_W_per_kg: 18.09813704978236
    mean_W_by_joint:
      right_wing: 0.00231850258272803
      left_wing: 0.00231850258272803
      abdomen: 6.741961647143255e-05
  active_bounds:
  - theta_m (upper)
  - psi_m (lower)
  - psi_0 (lower)
  - theta_A_m (upper)
  - theta_B (upper)
mean_velocity:
- 0.45
- 0.0
- 0.0
