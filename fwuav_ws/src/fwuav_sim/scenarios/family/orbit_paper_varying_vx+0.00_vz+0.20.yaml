# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [0.0, 0.0, 0.2] m/s NED); J = 0.077656
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: 0.12038161526341573
  right:
    phi_m: 0.5978744878272844
    phi_K: 0.869009094328032
    phi_0: -0.06304103517255562
    theta_m: 0.6981317007960961
    theta_C: 2.9444575115583778
    theta_0: 0.19521902433251084
    theta_a: 0.22372643644943768
    psi_m: 0.009993372035515882
    psi_a: 1.94959288976455
    psi_0: -0.06595054429921851
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.26179938779871353
    theta_A_0: 0.2702725281245236
    theta_A_a: 1.0387786960636787
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.7482971884021665
  x_dot:
  - -0.1969104142786283
  - 0.0
  - 0.13481011345570343
  Omega:
  - 0.0
  - -2.955146991161004
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.07765594406238992
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 2.339676121605372e-12
    x_dot_mps: 5.185830362154709e-11
    max_scaled_violation: 4.139121045909633e-12
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 2.339676121605372e-12
    - 7.161489075499826e-07
    - 1.994621182055033e-06
    x_dot_mps:
    - 5.185830362154709e-11
    - 2.8324111997334748e-05
    - 6.668579018160875e-05
    Omega_radps:
    - 4.139121045909725e-09
    - 0.0006555459083581461
    - 0.0020203253750032957
    J:
    - 0.07765594406238992
    - 0.07766001169887946
    - 0.07766304803648112
    J_change: 9.148010724713428e-05
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 300
    wall_s: 22.71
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
  - 0.2
  displacement_per_period_m:
  - 0.0
  - 0.0
  - 0.017010362411166064
  floquet_multipliers:
    modulus:
    - 997.0883777234567
    - 49.40453524585166
    - 1.0169675404213279
    - 1.0000000000001328
    - 1.0
    - 0.9999999999992654
    - 0.9515330642034046
    - 0.9515330642034046
    - 0.7092448848849552
    - 0.3140736614507364
    - 0.1026762772316738
    - 0.0029617870845320624
    real:
    - 997.0883777234567
    - 49.40453524585166
    - 1.0169675404213279
    - 1.0000000000001328
    - 1.0
    - 0.9999999999992654
    - 0.8260873044530261
    - 0.8260873044530261
    - -0.7092448848849552
    - 0.3140736614507364
    - 0.1026762772316738
    - 0.0029617870845320624
    imag:
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.47222339807960984
    - -0.47222339807960984
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 997.0883777234567
  power:
    mean_W: 0.004226696594433641
    mean_positive_W: 0.006021313167404904
    mean_positive_W_per_kg: 19.556067448538172
    mean_W_by_joint:
      right_wing: 0.0022466710204971886
      left_wing: 0.0022466710204971886
      abdomen: -0.0002666454465607368
  active_bounds:
  - theta_m (upper)
  - theta_A_m (upper)
mean_velocity:
- 0.0
- 0.0
- 0.2
