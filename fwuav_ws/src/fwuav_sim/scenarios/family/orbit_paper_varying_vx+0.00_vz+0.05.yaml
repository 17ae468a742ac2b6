# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [0.0, 0.0, 0.05] m/s NED); J = 0.064074
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: 0.09338444151643539
  right:
    phi_m: 0.6577950699188753
    phi_K: 0.8543606745002763
    phi_0: -0.16856592162303843
    theta_m: 0.6981317007977318
    theta_C: 3.0
    theta_0: 0.37956695064977963
    theta_a: 0.23992019695712494
    psi_m: 5.0779927890678105e-18
    psi_a: 2.7130186807396295
    psi_0: -0.03971579419392494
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
    theta_B: 0.7099692593553133
  x_dot:
  - -0.20291135550675693
  - 0.0
  - 0.006396835054235225
  Omega:
  - 0.0
  - -3.2582600587168447
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.06407436473537678
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 4.573917950417352e-15
    x_dot_mps: 1.1869501759963627e-13
    max_scaled_violation: 1.1066147997951249e-14
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 4.573917950417352e-15
    - 1.2900709342610557e-07
    - 6.663579132884073e-07
    x_dot_mps:
    - 1.1869501759963627e-13
    - 4.176064697879474e-06
    - 2.11942326069755e-05
    Omega_radps:
    - 6.115115750516391e-13
    - 0.00014253658293350568
    - 0.00064518318947826
    J:
    - 0.06407436473537678
    - 0.06408957360908601
    - 0.06409157426481056
    J_change: 0.00026858681322636664
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 36
    wall_s: 3.06
    message: Optimization terminated successfully
    continuation_from: hover_abdomen
    steps: 1
    step_mps: 0.05
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - 0.0
  - 0.0
  - 0.05
  displacement_per_period_m:
  - 0.0
  - 0.0
  - 0.004252590602791516
  floquet_multipliers:
    modulus:
    - 12.593494092476128
    - 1.249552570539944
    - 1.249552570539944
    - 1.125687992872376
    - 1.0000000000001328
    - 1.0
    - 0.9999999999996991
    - 0.999999999907101
    - 0.6983361306411924
    - 0.4371725602140207
    - 0.10338899035328646
    - 0.006233471088875969
    real:
    - 12.593494092476128
    - 0.5736038018318519
    - 0.5736038018318519
    - 1.125687992872376
    - 1.0000000000001328
    - 1.0
    - 0.9999999999996991
    - 0.999999999907101
    - 0.6983361306411924
    - 0.4371725602140207
    - 0.10338899035328646
    - 0.006233471088875969
    imag:
    - 0.0
    - 1.1101172483422763
    - -1.1101172483422763
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 12.593494092476128
  power:
    mean_W: 0.005014018336563593
    mean_positive_W: 0.006846194966824295
    mean_positive_W_per_kg: 22.235124932849285
    mean_W_by_joint:
      right_wing: 0.0025397049912895507
      left_wing: 0.0025397049912895507
      abdomen: -6.539164601550803e-05
  active_bounds:
  - theta_m (upper)
  - theta_C (upper)
  - psi_m (lower)
  - theta_A_m (upper)
mean_velocity:
- 0.0
- 0.0
- 0.05
