# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [0.0, 0.0, 0.25] m/s NED); J = 0.086697
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: 0.22162403142944082
  right:
    phi_m: 0.6081055997733846
    phi_K: 0.9499850804263622
    phi_0: -0.048502879456497484
    theta_m: 0.6981317007960048
    theta_C: 2.706674197138977
    theta_0: 0.10475466239781597
    theta_a: 0.09592667838250639
    psi_m: 0.022328347826620108
    psi_a: 1.1844613073283967
    psi_0: -0.04137777207441237
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.25810995323825203
    theta_A_0: 0.3617159174545067
    theta_A_a: 0.7463163088688739
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.7853886927778972
  x_dot:
  - -0.22858795501783397
  - 0.0
  - 0.1646556407295105
  Omega:
  - 0.0
  - -3.0245668702467308
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.08669728870357997
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 3.7009306693850283e-13
    x_dot_mps: 1.3778913056638288e-11
    max_scaled_violation: 1.089081602678732e-12
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 3.7009306693850283e-13
    - 1.0320946307294225e-06
    - 1.6233518931519938e-06
    x_dot_mps:
    - 1.3778913056638288e-11
    - 4.9197088010276804e-05
    - 5.599313126277145e-05
    Omega_radps:
    - 4.472280323857404e-10
    - 0.0013011831798204199
    - 0.0016777620514041303
    J:
    - 0.08669728870357997
    - 0.08669356480634838
    - 0.08669812081982148
    J_change: 5.2553075689959295e-05
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 300
    wall_s: 22.91
    message: Iteration limit reached
    continuation_from: hover_abdomen
    steps: 6
    step_mps: 0.05
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - 0.0
  - 0.0
  - 0.25
  displacement_per_period_m:
  - 0.0
  - 0.0
  - 0.02126295301395758
  floquet_multipliers:
    modulus:
    - 493.63570967145523
    - 26.644146939415794
    - 1.0223285391728651
    - 1.0
    - 0.9999999999996991
    - 0.9999999999992654
    - 0.9289044430385857
    - 0.9289044430385857
    - 0.7809499544282559
    - 0.3207003604578866
    - 0.11494913333333127
    - 0.00979939798431587
    real:
    - 493.63570967145523
    - 26.644146939415794
    - 1.0223285391728651
    - 1.0
    - 0.9999999999996991
    - 0.9999999999992654
    - 0.7798282924341433
    - 0.7798282924341433
    - -0.7809499544282559
    - 0.3207003604578866
    - 0.11494913333333127
    - 0.00979939798431587
    imag:
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.5047091227787281
    - -0.5047091227787281
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 493.63570967145523
  power:
    mean_W: 0.004221274482177976
    mean_positive_W: 0.005434885015929933
    mean_positive_W_per_kg: 17.65146156521576
    mean_W_by_joint:
      right_wing: 0.0022371836610052716
      left_wing: 0.0022371836610052716
      abdomen: -0.0002530928398325673
  active_bounds:
  - phi_K (upper)
  - theta_m (upper)
  - theta_B (upper)
mean_velocity:
- 0.0
- 0.0
- 0.25
