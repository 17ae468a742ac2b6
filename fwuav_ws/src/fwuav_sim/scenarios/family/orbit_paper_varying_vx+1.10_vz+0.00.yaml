# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [1.1, 0.0, 0.0] m/s NED); J = 0.196497
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: 0.20853926690697613
  right:
    phi_m: 0.573875528833221
    phi_K: 0.890745133579794
    phi_0: -0.4268365743820856
    theta_m: 0.5505268982796767
    theta_C: 1.0141053608898465
    theta_0: 0.11210791120200984
    theta_a: 0.4046278663020908
    psi_m: 5.839034659864898e-10
    psi_a: 3.1109053490440775
    psi_0: -0.07164714832870954
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.2617993871716172
    theta_A_0: 0.20943951024610424
    theta_A_a: 3.0314876978662757
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 8.420680486968746e-09
  x_dot:
  - 1.0654245342952806
  - 0.0
  - -0.3018239456137817
  Omega:
  - 0.0
  - 1.2675524437557337
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.19649702564707888
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 1.2060120956706949e-08
    x_dot_mps: 1.1833334701012004e-07
    max_scaled_violation: 9.876368367578438e-09
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 1.2060120956706949e-08
    - 5.631888379389928e-08
    - 8.493317001970551e-08
    x_dot_mps:
    - 1.1833334701012004e-07
    - 2.0349105227184403e-06
    - 8.652643212812892e-07
    Omega_radps:
    - 3.677770507914957e-06
    - 4.448880659313481e-05
    - 6.963898714351657e-05
    J:
    - 0.19649702564707888
    - 0.19652412444417283
    - 0.19652649935991262
    J_change: 0.00014999571996919292
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 300
    wall_s: 36.15
    message: Iteration limit reached
    continuation_from: hover_abdomen
    steps: 1
    step_mps: 0.05
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - 1.1
  - 0.0
  - 0.0
  displacement_per_period_m:
  - 0.09355699326141335
  - 0.0
  - 0.0
  floquet_multipliers:
    modulus:
    - 1.9287146140298261
    - 1.9287146140298261
    - 1.2621463060540459
    - 1.233101877781006
    - 1.0041374516769974
    - 1.000000000001
    - 1.0
    - 0.999999999999916
    - 0.908745191916186
    - 0.4866901999096939
    - 0.07868571975080872
    - 0.0023533708373100616
    real:
    - 0.9656035903627744
    - 0.9656035903627744
    - 1.2621463060540459
    - -1.233101877781006
    - 1.0041374516769974
    - 1.000000000001
    - 1.0
    - 0.999999999999916
    - -0.908745191916186
    - 0.4866901999096939
    - -0.07868571975080872
    - 0.0023533708373100616
    imag:
    - 1.6695956901749418
    - -1.6695956901749418
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 1.9287146140298261
  power:
    mean_W: 0.005060276908472256
    mean_positive_W: 0.005489599734300325
    mean_positive_W_per_kg: 17.829164450471986
    mean_W_by_joint:
      right_wing: 0.0024465768515466095
      left_wing: 0.0024465768515466095
      abdomen: 0.00016712320537903686
  active_bounds:
  - psi_m (lower)
  - theta_A_m (upper)
  - theta_A_0 (lower)
  - theta_B (lower)
mean_velocity:
- 1.1
- 0.0
- 0.0
