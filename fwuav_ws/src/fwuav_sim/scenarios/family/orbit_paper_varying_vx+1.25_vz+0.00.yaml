# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [1.25, 0.0, 0.0] m/s NED); J = 0.242938
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: 0.18895391832168337
  right:
    phi_m: 0.5766916667405851
    phi_K: 0.8842410074169031
    phi_0: -0.4608953491348974
    theta_m: 0.4838362009592052
    theta_C: 1.0204981266927327
    theta_0: 0.07333005435403078
    theta_a: 0.4396953195914289
    psi_m: 5.8743726254797055e-09
    psi_a: 2.7992108792289385
    psi_0: -0.0739037105199286
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.26179934986534364
    theta_A_0: 0.21642819013691128
    theta_A_a: 2.9925085535951377
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 3.8921443832966213e-07
  x_dot:
  - 1.2182199229635753
  - 0.0
  - -0.3304972378023972
  Omega:
  - 0.0
  - 3.1226572505306383
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.24293826579210778
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 3.522971579566397e-14
    x_dot_mps: 1.1326625942077266e-12
    max_scaled_violation: 1.1326495297225848e-13
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 3.524284727971811e-14
    - 5.170886883854211e-07
    - 3.0416551199015046e-07
    x_dot_mps:
    - 1.1326625942077266e-12
    - 9.898123231916182e-06
    - 6.483993334575049e-06
    Omega_radps:
    - 9.499201425545173e-11
    - 9.120900300585433e-05
    - 8.401487310205624e-05
    J:
    - 0.24293826579210778
    - 0.2429555389797915
    - 0.24295591350273502
    J_change: 7.264277848404136e-05
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 183
    wall_s: 15.86
    message: Optimization terminated successfully
    continuation_from: hover_abdomen
    steps: 1
    step_mps: 0.05
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - 1.25
  - 0.0
  - 0.0
  displacement_per_period_m:
  - 0.1063147650697879
  - 0.0
  - 0.0
  floquet_multipliers:
    modulus:
    - 32.038576126034116
    - 5.151223295929927
    - 3.123663645866461
    - 1.000000000001
    - 1.0000000000002411
    - 1.0
    - 0.8684092361901582
    - 0.8684092361901582
    - 0.7726352781776683
    - 0.5188819758424372
    - 0.1613958099951775
    - 0.014736092942567544
    real:
    - 32.038576126034116
    - 5.151223295929927
    - 3.123663645866461
    - 1.000000000001
    - 1.0000000000002411
    - 1.0
    - 0.8190722291734256
    - 0.8190722291734256
    - 0.7726352781776683
    - 0.5188819758424372
    - 0.1613958099951775
    - -0.014736092942567544
    imag:
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.288539919070567
    - -0.288539919070567
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 32.038576126034116
  power:
    mean_W: 0.005569854298480324
    mean_positive_W: 0.005953022267834189
    mean_positive_W_per_kg: 19.334271737038613
    mean_W_by_joint:
      right_wing: 0.002703601718888041
      left_wing: 0.002703601718888041
      abdomen: 0.00016265086070424192
  active_bounds:
  - psi_m (lower)
  - theta_A_m (upper)
  - theta_B (lower)
mean_velocity:
- 1.25
- 0.0
- 0.0
