# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [1.05, 0.0, 0.0] m/s NED); J = 0.186850
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: 0.17974069786058738
  right:
    phi_m: 0.580408799918972
    phi_K: 0.9009129934270137
    phi_0: -0.42683649886128167
    theta_m: 0.5677238273560192
    theta_C: 1.1947326784133647
    theta_0: 0.10947004682881678
    theta_a: 0.33497325978900044
    psi_m: 8.24450643804552e-13
    psi_a: 3.1109065393455477
    psi_0: -0.05565758125494239
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.26179938776608863
    theta_A_0: 0.20943951063992503
    theta_A_a: 3.06626903092867
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.07819679481660585
  x_dot:
  - 1.012297472238101
  - 0.0
  - -0.2924960339661922
  Omega:
  - 0.0
  - 0.2675525314540159
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.18684989625884874
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 1.874971717116194e-10
    x_dot_mps: 3.1767770342194517e-09
    max_scaled_violation: 3.176777008118137e-10
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 1.8749717118216505e-10
    - 2.2015588722644358e-07
    - 8.493634724618419e-08
    x_dot_mps:
    - 3.1767770342194517e-09
    - 5.091639223609767e-06
    - 1.958835819357322e-06
    Omega_radps:
    - 3.659012104417769e-08
    - 0.00014293436475915078
    - 8.672135743009735e-05
    J:
    - 0.18684989625884874
    - 0.18686459746541798
    - 0.18686398680382543
    J_change: 7.86792332433183e-05
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 300
    wall_s: 26.96
    message: Iteration limit reached
    continuation_from: hover_abdomen
    steps: 1
    step_mps: 0.05
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - 1.05
  - 0.0
  - 0.0
  displacement_per_period_m:
  - 0.08930440265862184
  - 0.0
  - 0.0
  floquet_multipliers:
    modulus:
    - 2.8761378668023303
    - 2.3261912824874704
    - 2.3261912824874704
    - 1.2791500147977393
    - 1.0081594057450685
    - 1.0
    - 0.999999999999916
    - 0.9999999999940612
    - 0.540617573609313
    - 0.4838216409181797
    - 0.10307618914516599
    - 0.047237124649847355
    real:
    - -2.8761378668023303
    - 1.2054548427974985
    - 1.2054548427974985
    - 1.2791500147977393
    - 1.0081594057450685
    - 1.0
    - 0.999999999999916
    - 0.9999999999940612
    - 0.540617573609313
    - 0.4838216409181797
    - -0.10307618914516599
    - 0.047237124649847355
    imag:
    - 0.0
    - -1.9894834768594487
    - 1.9894834768594487
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 2.8761378668023303
  power:
    mean_W: 0.004912202249980652
    mean_positive_W: 0.005382592580317365
    mean_positive_W_per_kg: 17.481625788624115
    mean_W_by_joint:
      right_wing: 0.002371930673474143
      left_wing: 0.002371930673474143
      abdomen: 0.00016834090303236504
  active_bounds:
  - psi_m (lower)
  - theta_A_m (upper)
  - theta_A_0 (lower)
mean_velocity:
- 1.05
- 0.0
- 0.0
