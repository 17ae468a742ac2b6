# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [0.6, 0.0, 0.0] m/s NED); J = 0.116603
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: -0.1472153999067879
  right:
    phi_m: 0.5735456812177293
    phi_K: 0.8849698961985436
    phi_0: -0.0694970718914801
    theta_m: 0.6981317007977318
    theta_C: 1.474095715144491
    theta_0: 0.09977928402637855
    theta_a: 0.4639021440701522
    psi_m: 4.11132889706507e-19
    psi_a: 2.7130166861542935
    psi_0: -0.08726646259971647
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.2617993877991494
    theta_A_0: 0.20943951023931953
    theta_A_a: 2.874699632505885
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.6153693153556364
  x_dot:
  - 0.49378255625977396
  - 0.0
  - -0.22774885055187727
  Omega:
  - 0.0
  - -0.6743743514344402
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.11660345798604108
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 6.952712854618127e-14
    x_dot_mps: 2.038326226386751e-12
    max_scaled_violation: 1.849909114781667e-13
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 6.952712854618127e-14
    - 1.614746133320309e-08
    - 1.675912580306946e-08
    x_dot_mps:
    - 2.038326226386751e-12
    - 8.382071976522547e-07
    - 6.565340175928418e-07
    Omega_radps:
    - 5.360822916066262e-12
    - 2.4860047737718105e-05
    - 2.4720790426591144e-05
    J:
    - 0.11660345798604108
    - 0.11664003561660266
    - 0.11664005691929255
    J_change: 0.00031387519618720274
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 70
    wall_s: 5.32
    message: Optimization terminated successfully
    continuation_from: hover_abdomen
    steps: 1
    step_mps: 0.05
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - 0.6
  - 0.0
  - 0.0
  displacement_per_period_m:
  - 0.05103108723349819
  - 0.0
  - 0.0
  floquet_multipliers:
    modulus:
    - 4.159411198801333
    - 1.4100572416565684
    - 1.4100572416565684
    - 1.0
    - 0.9999999999998258
    - 0.9999999999996991
    - 0.9999999999975306
    - 0.8400822982532528
    - 0.8400822982532528
    - 0.5299777397658422
    - 0.0743084734040243
    - 0.03882295970934139
    real:
    - 4.159411198801333
    - 0.8822058231418356
    - 0.8822058231418356
    - 1.0
    - 0.9999999999998258
    - 0.9999999999996991
    - 0.9999999999975306
    - 0.5939852300482722
    - 0.5939852300482722
    - 0.5299777397658422
    - 0.0743084734040243
    - 0.03882295970934139
    imag:
    - 0.0
    - 1.0999883228301863
    - -1.0999883228301863
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.594070546587666
    - -0.594070546587666
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 4.159411198801333
  power:
    mean_W: 0.0041863669994342935
    mean_positive_W: 0.004980352111619476
    mean_positive_W_per_kg: 16.175226085155817
    mean_W_by_joint:
      right_wing: 0.0020382630101068154
      left_wing: 0.0020382630101068154
      abdomen: 0.00010984097922066306
  active_bounds:
  - theta_m (upper)
  - psi_m (lower)
  - psi_0 (lower)
  - theta_A_m (upper)
  - theta_A_0 (lower)
mean_velocity:
- 0.6
- 0.0
- 0.0
