# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [0.0, 0.0, -0.15] m/s NED); J = 0.094589
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: 0.18992828853000115
  right:
    phi_m: 0.7169594545627045
    phi_K: 0.9499999999999997
    phi_0: -0.047647949378929876
    theta_m: 0.6981317007977318
    theta_C: 2.9090526040592763
    theta_0: 0.2704324976588624
    theta_a: 0.40662095160637257
    psi_m: 0.0
    psi_a: 2.084688624031374
    psi_0: -0.0746223792235371
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.2617993877991494
    theta_A_0: 0.26948027210711084
    theta_A_a: 2.5267013866821366
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.7853981633974483
  x_dot:
  - -0.2548302877032853
  - 0.0
  - -0.15630660489973283
  Omega:
  - 0.0
  - -0.5464136633511096
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.0945894524812753
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 2.451330137760535e-16
    x_dot_mps: 8.938729515185267e-15
    max_scaled_violation: 8.909539772616882e-16
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 2.451330137760535e-16
    - 2.281366709710556e-08
    - 7.236204518615108e-08
    x_dot_mps:
    - 8.938729515185267e-15
    - 2.2392362822514576e-06
    - 3.1249169857963567e-06
    Omega_radps:
    - 8.149094827845295e-14
    - 0.00011084681834827581
    - 8.164211286398881e-05
    J:
    - 0.0945894524812753
    - 0.09461331986764694
    - 0.09461341912585194
    J_change: 0.000253375444597131
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 55
    wall_s: 3.46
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
  - -0.15
  displacement_per_period_m:
  - 0.0
  - 0.0
  - -0.012757771808374547
  floquet_multipliers:
    modulus:
    - 16.19429514706854
    - 1.508131566010777
    - 1.0835087187205352
    - 1.0835087187205352
    - 1.0000000000175078
    - 1.0000000000001328
    - 1.0
    - 0.9999999999996991
    - 0.5932976593887298
    - 0.47083949967940686
    - 0.08346460881321534
    - 0.008610731612337866
    real:
    - 16.19429514706854
    - 1.508131566010777
    - 0.7357530682672382
    - 0.7357530682672382
    - 1.0000000000175078
    - 1.0000000000001328
    - 1.0
    - 0.9999999999996991
    - 0.5932976593887298
    - 0.47083949967940686
    - 0.08346460881321534
    - 0.008610731612337866
    imag:
    - 0.0
    - 0.0
    - -0.7953983694217388
    - 0.7953983694217388
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 16.19429514706854
  power:
    mean_W: 0.0060372618415486775
    mean_positive_W: 0.008277423301067434
    mean_positive_W_per_kg: 26.883479379887735
    mean_W_by_joint:
      right_wing: 0.0030136936314877436
      left_wing: 0.0030136936314877436
      abdomen: 9.874578573190458e-06
  active_bounds:
  - phi_K (upper)
  - theta_m (upper)
  - psi_m (lower)
  - theta_A_m (upper)
  - theta_B (upper)
mean_velocity:
- 0.0
- 0.0
- -0.15
