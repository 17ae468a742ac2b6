# Hover orbit from ./fwuav hover (variant consistent, abdomen fixed); J = 0.077930
model:
  variant: consistent
kinematics:
  f: 11.758404999957522
  beta: 0.4562523336310742
  right:
    phi_m: 0.6608541168304206
    phi_K: 0.0019200018125170714
    phi_0: 0.024723372957035875
    theta_m: 0.6981317007769313
    theta_C: 2.9999999995502717
    theta_0: 0.037829632022921764
    theta_a: 0.27828868409130336
    psi_m: 2.4841299159002275e-12
    psi_a: 3.110432830864006
    psi_0: -0.08726646259062155
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.0
    theta_A_0: 0.7853981282837174
    theta_A_a: 0.0
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.7853981621496985
  x_dot:
  - -0.26206706443086303
  - -4.497519067471818e-15
  - 0.006956697565615722
  Omega:
  - 0.0
  - -4.999999916783567
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.07792964038459431
  abdomen: fixed
  substeps_per_period: 200
  residuals:
    x_m: 1.2971754552605493e-09
    x_dot_mps: 7.83319681000821e-08
    max_scaled_violation: 7.823171772891602e-09
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 300
    wall_s: 227.25
    message: Iteration limit reached
    polished_from: hover_no_abdomen
    best_start: 0
    finished_starts: 1
    feasible_starts: 1
    total_wall_s: 227.8
    time_limit_reached: false
