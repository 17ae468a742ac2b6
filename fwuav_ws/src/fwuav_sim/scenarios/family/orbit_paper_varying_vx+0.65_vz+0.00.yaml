# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [0.65, 0.0, 0.0] m/s NED); J = 0.122504
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: -0.09358772117530474
  right:
    phi_m: 0.5694415579564205
    phi_K: 0.898043323212455
    phi_0: -0.09961136029823157
    theta_m: 0.6981317007977318
    theta_C: 1.4942819727473806
    theta_0: 0.08738597443684308
    theta_a: 0.448647929046392
    psi_m: 1.8982340579268442e-08
    psi_a: 2.713022262471439
    psi_0: -0.0872664364103797
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.26179938481579956
    theta_A_0: 0.2094395518002379
    theta_A_a: 2.9369887835111146
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.5368297781891529
  x_dot:
  - 0.5535934414392318
  - 0.0
  - -0.23505379869057275
  Omega:
  - 0.0
  - -1.0459773079031527
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.12250426578630365
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 1.1695667859554778e-15
    x_dot_mps: 4.9316161081034975e-14
    max_scaled_violation: 4.926614671774132e-15
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 1.1695667859554778e-15
    - 1.3662646882766646e-07
    - 9.592051857438016e-08
    x_dot_mps:
    - 4.9316161081034975e-14
    - 2.5009229811914226e-06
    - 1.3351706251694921e-06
    Omega_radps:
    - 8.943960002831275e-13
    - 1.0894987636067555e-05
    - 6.086431039387108e-06
    J:
    - 0.12250426578630365
    - 0.12251889434803914
    - 0.12252152938549882
    J_change: 0.00014092243306272932
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 112
    wall_s: 9.18
    message: Optimization terminated successfully
    continuation_from: hover_abdomen
    steps: 1
    step_mps: 0.05
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - 0.65
  - 0.0
  - 0.0
  displacement_per_period_m:
  - 0.05528367783628971
  - 0.0
  - 0.0
  floquet_multipliers:
    modulus:
    - 5.393831174531697
    - 2.0706028512889607
    - 1.5664182153050785
    - 1.5664182153050785
    - 1.079704059397792
    - 1.000000000001
    - 1.0
    - 0.9999999999996991
    - 0.5881011021949099
    - 0.5031442738918235
    - 0.5031442738918235
    - 0.003075786304408263
    real:
    - -5.393831174531697
    - 2.0706028512889607
    - 0.6213234891092279
    - 0.6213234891092279
    - 1.079704059397792
    - 1.000000000001
    - 1.0
    - 0.9999999999996991
    - 0.5881011021949099
    - 0.4248332016093995
    - 0.4248332016093995
    - 0.003075786304408263
    imag:
    - 0.0
    - 0.0
    - -1.4379232062668308
    - 1.4379232062668308
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.269575427590197
    - -0.269575427590197
    - 0.0
    largest_modulus: 5.393831174531697
  power:
    mean_W: 0.004087904403141193
    mean_positive_W: 0.0048628323026082875
    mean_positive_W_per_kg: 15.793544341046728
    mean_W_by_joint:
      right_wing: 0.0019797337675776555
      left_wing: 0.0019797337675776555
      abdomen: 0.00012843686798588206
  active_bounds:
  - theta_m (upper)
  - psi_m (lower)
  - psi_0 (lower)
  - theta_A_m (upper)
  - theta_A_0 (lower)
mean_velocity:
- 0.65
- 0.0
- 0.0
