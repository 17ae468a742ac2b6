# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [0.55, 0.0, 0.0] m/s NED); J = 0.111193
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: -0.21112495720275473
  right:
    phi_m: 0.5784547492603598
    phi_K: 0.862614386492271
    phi_0: -0.039324907674041155
    theta_m: 0.6981317007977318
    theta_C: 1.387434074783608
    theta_0: 0.12152974900307453
    theta_a: 0.4887990686549105
    psi_m: 3.4711950221683725e-18
    psi_a: 2.7130166861542935
    psi_0: -0.08726646208827014
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.2617993877991494
    theta_A_0: 0.20943951029398616
    theta_A_a: 2.844620986097491
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.6939091316953813
  x_dot:
  - 0.433194500967322
  - 0.0
  - -0.2220255381596183
  Omega:
  - 0.0
  - -0.45669287793129426
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.11119349409022553
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 3.5999812104909924e-14
    x_dot_mps: 1.1319751915093097e-12
    max_scaled_violation: 1.1312062397905721e-13
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 3.5999812104909924e-14
    - 7.273043490399769e-08
    - 5.8166820370616754e-08
    x_dot_mps:
    - 1.1319751915093097e-12
    - 8.24715760912263e-07
    - 5.45939323595728e-07
    Omega_radps:
    - 1.3784529389885015e-12
    - 1.574992677777498e-06
    - 3.842945162646494e-07
    J:
    - 0.11119349409022553
    - 0.11122160268482165
    - 0.11122217100641597
    J_change: 0.00025790102582062
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 118
    wall_s: 9.75
    message: Optimization terminated successfully
    continuation_from: hover_abdomen
    steps: 1
    step_mps: 0.05
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - 0.55
  - 0.0
  - 0.0
  displacement_per_period_m:
  - 0.04677849663070668
  - 0.0
  - 0.0
  floquet_multipliers:
    modulus:
    - 4.61950491420653
    - 1.3620786848640933
    - 1.3620786848640933
    - 1.000000000001
    - 1.0000000000000768
    - 1.0
    - 0.9999999999508224
    - 0.8455115945430252
    - 0.8455115945430252
    - 0.5651187191454083
    - 0.07747089675222818
    - 0.037425337947477995
    real:
    - 4.61950491420653
    - 0.8941482376295069
    - 0.8941482376295069
    - 1.000000000001
    - 1.0000000000000768
    - 1.0
    - 0.9999999999508224
    - 0.6470438690618323
    - 0.6470438690618323
    - 0.5651187191454083
    - 0.07747089675222818
    - 0.037425337947477995
    imag:
    - 0.0
    - 1.0275004977639401
    - -1.0275004977639401
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.5442647223697155
    - -0.5442647223697155
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 4.61950491420653
  power:
    mean_W: 0.004362466375225372
    mean_positive_W: 0.005147431464132547
    mean_positive_W_per_kg: 16.717867697734807
    mean_W_by_joint:
      right_wing: 0.00213160805004337
      left_wing: 0.00213160805004337
      abdomen: 9.925027513863223e-05
  active_bounds:
  - theta_m (upper)
  - psi_m (lower)
  - psi_0 (lower)
  - theta_A_m (upper)
  - theta_A_0 (lower)
mean_velocity:
- 0.55
- 0.0
- 0.0
