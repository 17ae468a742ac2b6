# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [0.85, 0.0, 0.0] m/s NED); J = 0.152632
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: 0.037456174910627874
  right:
    phi_m: 0.5646119593545371
    phi_K: 0.9398286529870062
    phi_0: -0.22148242806706325
    theta_m: 0.6431656170821012
    theta_C: 1.440530353389544
    theta_0: 0.06681683553796582
    theta_a: 0.36742598571558205
    psi_m: 8.782717713464868e-11
    psi_a: 2.816742322525614
    psi_0: -0.08720582430286009
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.2617993877991494
    theta_A_0: 0.20943951026309832
    theta_A_a: 3.087649665294539
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.29629900815149957
  x_dot:
  - 0.7874973316656294
  - 0.0
  - -0.26334319362487907
  Omega:
  - 0.0
  - -2.1060165845025987
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.15263179463596038
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 4.149833588111119e-14
    x_dot_mps: 1.1288094656071596e-12
    max_scaled_violation: 1.1084466677857564e-13
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 4.149833588111119e-14
    - 6.921000342196793e-08
    - 1.3807633933664004e-08
    x_dot_mps:
    - 1.1288094656071596e-12
    - 3.8446771893332845e-06
    - 2.4873238139276503e-06
    Omega_radps:
    - 2.6660007536618484e-11
    - 0.00015977314191184533
    - 0.00014727360376154408
    J:
    - 0.15263179463596038
    - 0.15267705159586265
    - 0.15267752506624085
    J_change: 0.0002996127405141416
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 105
    wall_s: 14.89
    message: Optimization terminated successfully
    continuation_from: hover_abdomen
    steps: 1
    step_mps: 0.05
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - 0.85
  - 0.0
  - 0.0
  displacement_per_period_m:
  - 0.07229404024745577
  - 0.0
  - 0.0
  floquet_multipliers:
    modulus:
    - 56.65058765681586
    - 16.698440788909636
    - 1.615176356235966
    - 1.151112469378784
    - 1.151112469378784
    - 1.000000000001
    - 1.0
    - 0.999999999999672
    - 0.7116805813018148
    - 0.6191902247773446
    - 0.1948090482927946
    - 0.1552785833388537
    real:
    - 56.65058765681586
    - -16.698440788909636
    - 1.615176356235966
    - 1.1112012212689282
    - 1.1112012212689282
    - 1.000000000001
    - 1.0
    - 0.999999999999672
    - 0.7116805813018148
    - 0.6191902247773446
    - 0.1948090482927946
    - 0.1552785833388537
    imag:
    - 0.0
    - 0.0
    - 0.0
    - 0.30048587822019895
    - -0.30048587822019895
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 56.65058765681586
  power:
    mean_W: 0.004119278625663494
    mean_positive_W: 0.0047269006807099155
    mean_positive_W_per_kg: 15.352064568723337
    mean_W_by_joint:
      right_wing: 0.0019743706500227067
      left_wing: 0.0019743706500227067
      abdomen: 0.00017053732561807995
  active_bounds:
  - psi_m (lower)
  - theta_A_m (upper)
  - theta_A_0 (lower)
mean_velocity:
- 0.85
- 0.0
- 0.0
