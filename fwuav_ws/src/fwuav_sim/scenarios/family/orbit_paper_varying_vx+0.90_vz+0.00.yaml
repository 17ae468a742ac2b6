# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [0.9, 0.0, 0.0] m/s NED); J = 0.159527
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: 0.060666729805297526
  right:
    phi_m: 0.5838138263460988
    phi_K: 0.9469102898399206
    phi_0: -0.3168446786074455
    theta_m: 0.6266491341107995
    theta_C: 1.3587057900546802
    theta_0: 0.12933308141428373
    theta_a: 0.31881667948302594
    psi_m: 2.9372843850120724e-08
    psi_a: 2.8167342960442956
    psi_0: -0.06975255437630302
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.2617993877991494
    theta_A_0: 0.20943951023931953
    theta_A_a: 3.1378277483765284
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.21775976487663512
  x_dot:
  - 0.8485590884096766
  - 0.0
  - -0.27577163974117785
  Omega:
  - 0.0
  - -2.0664635539283567
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.15952659035950068
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 2.8185338603651038e-14
    x_dot_mps: 5.066485015552247e-13
    max_scaled_violation: 3.812505866562788e-14
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 2.8171481104301428e-14
    - 1.8534246839161922e-07
    - 1.3532198923821318e-07
    x_dot_mps:
    - 5.066485015552247e-13
    - 1.9694214941639335e-06
    - 1.076380096492062e-06
    Omega_radps:
    - 3.7284397795091386e-11
    - 1.9369743461172817e-05
    - 4.7354287858514255e-05
    J:
    - 0.15952659035950068
    - 0.15956701651030578
    - 0.1595669542229908
    J_change: 0.000253413244237205
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 96
    wall_s: 9.04
    message: Optimization terminated successfully
    continuation_from: hover_abdomen
    steps: 1
    step_mps: 0.05
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - 0.9
  - 0.0
  - 0.0
  displacement_per_period_m:
  - 0.0765466308502473
  - 0.0
  - 0.0
  floquet_multipliers:
    modulus:
    - 6.369395122063564
    - 1.9748348077593438
    - 1.9748348077593438
    - 1.0294894804124324
    - 1.000000000001
    - 1.0
    - 0.999999999999916
    - 0.9161474814340381
    - 0.9161474814340381
    - 0.4775979554053471
    - 0.03308647014676789
    - 0.027002692547610337
    real:
    - 6.369395122063564
    - 0.97411048094591
    - 0.97411048094591
    - 1.0294894804124324
    - 1.000000000001
    - 1.0
    - 0.999999999999916
    - 0.5890787027651734
    - 0.5890787027651734
    - 0.4775979554053471
    - -0.03308647014676789
    - -0.027002692547610337
    imag:
    - 0.0
    - 1.717871150246494
    - -1.717871150246494
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - -0.7016498340956348
    - 0.7016498340956348
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 6.369395122063564
  power:
    mean_W: 0.004512773089224619
    mean_positive_W: 0.005077188808728498
    mean_positive_W_per_kg: 16.489733058553096
    mean_W_by_joint:
      right_wing: 0.0021673553299434564
      left_wing: 0.0021673553299434564
      abdomen: 0.0001780624293377069
  active_bounds:
  - psi_m (lower)
  - theta_A_m (upper)
  - theta_A_0 (lower)
mean_velocity:
- 0.9
- 0.0
- 0.0
