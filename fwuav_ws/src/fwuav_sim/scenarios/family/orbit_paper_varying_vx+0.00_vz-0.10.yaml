# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [0.0, 0.0, -0.1] m/s NED); J = 0.083432
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: 0.08782652728833301
  right:
    phi_m: 0.7122252362894251
    phi_K: 0.9250355681193565
    phi_0: -0.105504968879648
    theta_m: 0.6981317007977318
    theta_C: 2.851726858255689
    theta_0: 0.359627338533379
    theta_a: 0.31206184057912567
    psi_m: 2.8336757938778184e-19
    psi_a: 2.084688624031374
    psi_0: -0.057169086703593795
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.2617993877991494
    theta_A_0: 0.2118844067912984
    theta_A_a: 2.246599339594084
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.7654082832998707
  x_dot:
  - -0.23220708996951284
  - 0.0
  - -0.12468805488130792
  Omega:
  - 0.0
  - -1.5464136633510979
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.08343216860249025
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 4.6974923175526207e-14
    x_dot_mps: 1.957194544075107e-12
    max_scaled_violation: 1.8655771372166898e-13
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 4.6974923175526207e-14
    - 3.1268268699469695e-08
    - 9.060848557924089e-08
    x_dot_mps:
    - 1.957194544075107e-12
    - 4.773751593104083e-06
    - 7.568229496008224e-06
    Omega_radps:
    - 3.2884361904067384e-11
    - 0.0003894433766116201
    - 0.0003933997667420197
    J:
    - 0.08343216860249025
    - 0.08349369827315757
    - 0.08349403733786324
    J_change: 0.0007415453344831873
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 102
    wall_s: 20.11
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
  - -0.1
  displacement_per_period_m:
  - 0.0
  - 0.0
  - -0.008505181205583032
  floquet_multipliers:
    modulus:
    - 14.45058216889582
    - 1.3193956412757684
    - 1.2002141786494527
    - 1.2002141786494527
    - 1.0000000000470324
    - 1.0
    - 0.999999999999916
    - 0.9999999999992654
    - 0.5420342481551774
    - 0.5050398520143887
    - 0.08701612519027568
    - 0.007788357902220528
    real:
    - 14.45058216889582
    - 1.3193956412757684
    - 0.7027187110775301
    - 0.7027187110775301
    - 1.0000000000470324
    - 1.0
    - 0.999999999999916
    - 0.9999999999992654
    - 0.5420342481551774
    - 0.5050398520143887
    - 0.08701612519027568
    - 0.007788357902220528
    imag:
    - 0.0
    - 0.0
    - -0.9729853481593209
    - 0.9729853481593209
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 14.45058216889582
  power:
    mean_W: 0.0057146498264166465
    mean_positive_W: 0.007758516392615522
    mean_positive_W_per_kg: 25.19816951158013
    mean_W_by_joint:
      right_wing: 0.0028897125788829824
      left_wing: 0.0028897125788829837
      abdomen: -6.477533134931974e-05
  active_bounds:
  - theta_m (upper)
  - psi_m (lower)
  - theta_A_m (upper)
mean_velocity:
- 0.0
- 0.0
- -0.1
