# Hover orbit from ./fwuav hover (variant paper, abdomen fixed); J = 0.062765
model:
  variant: paper
kinematics:
  f: 11.758404999969017
  beta: 0.6283185272999324
  right:
    phi_m: 0.7730136391745742
    phi_K: 1.0
    phi_0: -0.5359706068995679
    theta_m: 0.6981301028998279
    theta_C: 2.999999979357879
    theta_0: 0.4937159096002848
    theta_a: 0.3671311673602413
    psi_m: 2.6163729124796956e-08
    psi_a: 2.6676922900636666
    psi_0: 0.08232175206395544
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.0
    theta_A_0: 0.20943961550268275
    theta_A_a: 0.0
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.011475139577236169
  x_dot:
  - -0.27277802532888634
  - 1.232595164407831e-32
  - -0.10991701962555153
  Omega:
  - 0.0
  - 3.9628191980595813
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.06276522226713263
  abdomen: fixed
  substeps_per_period: 200
  residuals:
    x_m: 1.5354009721200437e-11
    x_dot_mps: 3.271238973087469e-10
    max_scaled_violation: 2.5064761377535662e-11
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 300
    wall_s: 247.11
    message: 'polished: Iteration limit reached'
    starts: 24
    seed: 2
    workers: 1
    screened: 4096
    polished_best: 3
    best_start: 1
    finished_starts: 21
    feasible_starts: 6
    total_wall_s: 2188.3
    time_limit_reached: true
