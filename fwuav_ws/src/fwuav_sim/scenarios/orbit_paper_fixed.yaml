# Hover orbit from ./fwuav hover (variant paper, abdomen fixed); J = 0.076391
model:
  variant: paper
kinematics:
  f: 11.758405
  beta: 0.35838462714179237
  right:
    phi_m: 0.6190944744959719
    phi_K: 0.001
    phi_0: 0.053286427584565525
    theta_m: 0.6981317007977318
    theta_C: 3.0
    theta_0: 0.08216069210996556
    theta_a: 0.2969698431652918
    psi_m: 8.019415201297895e-24
    psi_a: 3.1108711151425585
    psi_0: -0.08726646259971646
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.0
    theta_A_0: 0.7853981633974481
    theta_A_a: 0.0
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.7853981633974483
  x_dot:
  - -0.25318126220791004
  - -1.7471067287677282e-15
  - -0.014004539779603335
  Omega:
  - 0.0
  - -4.999999999999995
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.07639102143927051
  abdomen: fixed
  substeps_per_period: 200
  residuals:
    x_m: 4.289594692901766e-15
    x_dot_mps: 7.998446484338794e-14
    max_scaled_violation: 5.995204332975845e-15
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 63
    wall_s: 36.26
    message: Optimization terminated successfully
    polished_from: hover_no_abdomen
    best_start: 0
    finished_starts: 1
    feasible_starts: 1
    total_wall_s: 36.7
    time_limit_reached: false
