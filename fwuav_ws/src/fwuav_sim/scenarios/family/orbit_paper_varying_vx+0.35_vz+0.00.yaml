# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [0.35, 0.0, 0.0] m/s NED); J = 0.095545
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: -0.17423511283900606
  right:
    phi_m: 0.6226204969345196
    phi_K: 0.9271328416427089
    phi_0: 0.03154370563174372
    theta_m: 0.6981317007977318
    theta_C: 2.047433291666292
    theta_0: 0.1938814179710247
    theta_a: 0.37661374116840607
    psi_m: 0.0
    psi_a: 2.7130188889584117
    psi_0: -0.08726646259971642
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.2617993877991494
    theta_A_0: 0.40430482929348993
    theta_A_a: 2.5147656993700394
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.7545082849030719
  x_dot:
  - 0.2063848140348452
  - 0.0
  - -0.17690031608538243
  Omega:
  - 0.0
  - -1.2748577438783038
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.09554482131373401
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 4.4465903261796084e-15
    x_dot_mps: 1.365358240554808e-13
    max_scaled_violation: 1.184607967275042e-14
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 4.4465903261796084e-15
    - 9.528483853955044e-09
    - 1.0291873101845493e-08
    x_dot_mps:
    - 1.365358240554808e-13
    - 2.2697356359772456e-07
    - 1.1531568907895538e-07
    Omega_radps:
    - 1.3567519009551914e-13
    - 4.128792988833396e-06
    - 1.6344382396393797e-06
    J:
    - 0.09554482131373401
    - 0.09560158531912594
    - 0.09560170844248875
    J_change: 0.0005953973012094311
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 119
    wall_s: 14.2
    message: Optimization terminated successfully
    continuation_from: hover_abdomen
    steps: 1
    step_mps: 0.05
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - 0.35
  - 0.0
  - 0.0
  displacement_per_period_m:
  - 0.02976813421954061
  - 0.0
  - 0.0
  floquet_multipliers:
    modulus:
    - 5.623994156899247
    - 1.207537498214754
    - 1.207537498214754
    - 1.0000000000001328
    - 1.0
    - 0.9999999999992654
    - 0.9999999999732763
    - 0.862278073266984
    - 0.862278073266984
    - 0.6349373913638382
    - 0.09320290402368607
    - 0.037333570010190525
    real:
    - 5.623994156899247
    - 0.8739473810353899
    - 0.8739473810353899
    - 1.0000000000001328
    - 1.0
    - 0.9999999999992654
    - 0.9999999999732763
    - 0.7184977842620005
    - 0.7184977842620005
    - 0.6349373913638382
    - 0.09320290402368607
    - 0.037333570010190525
    imag:
    - 0.0
    - 0.8332843360919067
    - -0.8332843360919067
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.4767435470435002
    - -0.4767435470435002
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 5.623994156899247
  power:
    mean_W: 0.004706457429488404
    mean_positive_W: 0.00591820830362961
    mean_positive_W_per_kg: 19.22120267499061
    mean_W_by_joint:
      right_wing: 0.0023495105997469756
      left_wing: 0.0023495105997469756
      abdomen: 7.436229994452645e-06
  active_bounds:
  - theta_m (upper)
  - psi_m (lower)
  - psi_0 (lower)
  - theta_A_m (upper)
mean_velocity:
- 0.35
- 0.0
- 0.0
