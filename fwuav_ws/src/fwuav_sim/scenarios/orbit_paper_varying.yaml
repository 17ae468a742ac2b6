# Hover orbit from ./fwuav hover (variant paper, abdomen varying); J = 0.054083
model:
  variant: paper
kinematics:
  f: 11.758404999999492
  beta: 0.5386432618709452
  right:
    phi_m: 0.600093053192308
    phi_K: 0.4322564089256074
    phi_0: 0.0059327027746644825
    theta_m: 0.6981317007977227
    theta_C: 2.9999999999991425
    theta_0: 0.07237188794525161
    theta_a: 0.40941953280909
    psi_m: 0.0635035394690503
    psi_a: -0.15109364840736747
    psi_0: -0.02375921507099981
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.2617993877991196
    theta_A_0: 0.6865356041590533
    theta_A_a: 2.0024011838950453
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.5828185787287918
  x_dot:
  - -0.21248819503998223
  - 1.218980548241685e-25
  - 0.006554727097783084
  Omega:
  - 0.0
  - 1.0898462249502852
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.05408250981597059
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 2.7178498060968206e-13
    x_dot_mps: 9.638113102909751e-12
    max_scaled_violation: 8.970553466713938e-13
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 300
    wall_s: 265.57
    message: 'polished: Iteration limit reached'
    starts: 24
    seed: 1
    workers: 1
    screened: 4096
    polished_best: 3
    best_start: 13
    finished_starts: 18
    feasible_starts: 5
    total_wall_s: 2276.4
    time_limit_reached: true
