# Hover orbit from ./fwuav hover (variant paper, abdomen varying); J = 0.056495
model:
  variant: paper
kinematics:
  f: 11.758405
  beta: 0.5187644271032614
  right:
    phi_m: 0.6314754833942022
    phi_K: 0.8059996931785747
    phi_0: 0.005792414369719467
    theta_m: 0.6981317007977318
    theta_C: 2.9999999995726947
    theta_0: -0.0002489471791391602
    theta_a: 0.18512071517540485
    psi_m: 9.615730939345112e-13
    psi_a: 2.7129919799954316
    psi_0: -0.0872664625987549
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.2617993877991494
    theta_A_0: 0.573367491993903
    theta_A_a: 1.9428353000181904
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.7853981616601629
  x_dot:
  - -0.20815528074191667
  - 2.416790056946e-16
  - 0.022832594909513244
  Omega:
  - 0.0
  - -4.999999999808044
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.0564946916786945
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 1.453958407364953e-14
    x_dot_mps: 9.703031730800014e-14
    max_scaled_violation: 1.3928335345974804e-14
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 192
    wall_s: 71.25
    message: Optimization terminated successfully
    polished_from: hover_abdomen
    best_start: 0
    finished_starts: 1
    feasible_starts: 1
    total_wall_s: 71.6
    time_limit_reached: false
