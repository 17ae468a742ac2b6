# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [0.0, 0.0, -0.25] m/s NED); J = 0.124859
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: 0.308030570755668
  right:
    phi_m: 0.7087413820308837
    phi_K: 0.8460401534973664
    phi_0: -0.0111500640179031
    theta_m: 0.698131700797287
    theta_C: 2.6030007369284864
    theta_0: 0.203907670599518
    theta_a: 0.5965469571661379
    psi_m: 4.639813505553114e-13
    psi_a: 2.0846858744332555
    psi_0: -0.08726646244977605
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.26179938779437456
    theta_A_0: 0.3846717777777473
    theta_A_a: 2.7597981098570776
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.7853981633816832
  x_dot:
  - -0.28186662346960156
  - 0.0
  - -0.24739768095604955
  Omega:
  - 0.0
  - 0.8841398673115056
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.12485914883345084
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 6.127080090997475e-12
    x_dot_mps: 2.1305359851397728e-10
    max_scaled_violation: 1.868781240865758e-11
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 6.127080090997475e-12
    - 1.6873424675547157e-07
    - 1.0148638038109689e-07
    x_dot_mps:
    - 2.1305359851397728e-10
    - 6.493838404251044e-06
    - 5.726444537506671e-06
    Omega_radps:
    - 6.190187584742557e-09
    - 5.6042022064439756e-05
    - 0.00020813058973201404
    J:
    - 0.12485914883345084
    - 0.12486342853357121
    - 0.12486864948949336
    J_change: 7.609098837598495e-05
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 300
    wall_s: 54.14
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
  - -0.25
  displacement_per_period_m:
  - 0.0
  - 0.0
  - -0.02126295301395758
  floquet_multipliers:
    modulus:
    - 3.621905471225213
    - 3.621905471225213
    - 1.9410537652721955
    - 1.0
    - 0.9999999999994823
    - 0.9999999999992654
    - 0.9628609147593408
    - 0.8949803587408531
    - 0.6716667451122185
    - 0.1817574986139743
    - 0.1817574986139743
    - 0.041568943577183624
    real:
    - 2.0139484444596736
    - 2.0139484444596736
    - 1.9410537652721955
    - 1.0
    - 0.9999999999994823
    - 0.9999999999992654
    - -0.9628609147593408
    - 0.8949803587408531
    - 0.6716667451122185
    - 0.10984974890962343
    - 0.10984974890962343
    - 0.041568943577183624
    imag:
    - 3.0103506283404253
    - -3.0103506283404253
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.14480614961700197
    - -0.14480614961700197
    - 0.0
    largest_modulus: 3.621905471225213
  power:
    mean_W: 0.006853851476566622
    mean_positive_W: 0.008778030402105437
    mean_positive_W_per_kg: 28.509354992222917
    mean_W_by_joint:
      right_wing: 0.0033780091776069096
      left_wing: 0.0033780091776069096
      abdomen: 9.783312135280345e-05
  active_bounds:
  - theta_m (upper)
  - psi_m (lower)
  - psi_0 (lower)
  - theta_A_m (upper)
  - theta_B (upper)
mean_velocity:
- 0.0
- 0.0
- -0.25
