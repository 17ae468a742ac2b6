# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [0.95, 0.0, 0.0] m/s NED); J = 0.169786
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: 0.07558008474515072
  right:
    phi_m: 0.5934571435443209
    phi_K: 0.9495477159262637
    phi_0: -0.37055881284444697
    theta_m: 0.6053445414631059
    theta_C: 1.194732678277581
    theta_0: 0.15779962194741018
    theta_a: 0.2973083478602981
    psi_m: 3.569086826018705e-10
    psi_a: 3.1415925969390432
    psi_0: -0.06940820814491193
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.2617993877991494
    theta_A_0: 0.2298814974188155
    theta_A_a: 3.1415055650721744
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.16020604052644533
  x_dot:
  - 0.9054929197528389
  - 0.0
  - -0.28750343361581093
  Omega:
  - 0.0
  - -1.4347553306371257
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.16978587797249226
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 1.1741534882578477e-10
    x_dot_mps: 2.4392474001913714e-09
    max_scaled_violation: 2.3320781972202556e-10
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 1.1741534882578477e-10
    - 4.743041682022899e-07
    - 4.566501344961788e-07
    x_dot_mps:
    - 2.4392474001913714e-09
    - 6.007339601736773e-06
    - 6.501423477863467e-06
    Omega_radps:
    - 2.1407343453461184e-08
    - 7.30311528629457e-05
    - 4.80160411131525e-05
    J:
    - 0.16978587797249226
    - 0.16981100595955476
    - 0.16981193384559906
    J_change: 0.0001534631349671352
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 300
    wall_s: 29.63
    message: Iteration limit reached
    continuation_from: hover_abdomen
    steps: 1
    step_mps: 0.05
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - 0.95
  - 0.0
  - 0.0
  displacement_per_period_m:
  - 0.08079922145303879
  - 0.0
  - 0.0
  floquet_multipliers:
    modulus:
    - 22.628032900847337
    - 2.13656946008399
    - 2.13656946008399
    - 1.0102545999718064
    - 1.000000000001
    - 1.0
    - 0.9999999999996991
    - 0.9511732590596494
    - 0.9511732590596494
    - 0.525295291692608
    - 0.22033901751146967
    - 0.027872649305906293
    real:
    - 22.628032900847337
    - 0.6374025701356693
    - 0.6374025701356693
    - 1.0102545999718064
    - 1.000000000001
    - 1.0
    - 0.9999999999996991
    - 0.7402923932960827
    - 0.7402923932960827
    - 0.525295291692608
    - -0.22033901751146967
    - -0.027872649305906293
    imag:
    - 0.0
    - 2.0392761022843464
    - -2.0392761022843464
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.5972417778237831
    - -0.5972417778237831
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 22.628032900847337
  power:
    mean_W: 0.004830156008057267
    mean_positive_W: 0.005338927392430739
    mean_positive_W_per_kg: 17.33980965388353
    mean_W_by_joint:
      right_wing: 0.002326313990955486
      left_wing: 0.002326313990955486
      abdomen: 0.00017752802614629456
  active_bounds:
  - psi_m (lower)
  - psi_a (upper)
  - theta_A_m (upper)
  - theta_A_a (upper)
mean_velocity:
- 0.95
- 0.0
- 0.0
