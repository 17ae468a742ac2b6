# Hover orbit from ./fwuav hover (variant consistent, abdomen varying); J = 0.057736
model:
  variant: consistent
kinematics:
  f: 11.758404994267856
  beta: 0.5933447065648818
  right:
    phi_m: 0.6731326974627589
    phi_K: 0.8093548599974825
    phi_0: 0.0177065862645408
    theta_m: 0.6981317007971166
    theta_C: 2.9999997115153607
    theta_0: -0.02556181085318247
    theta_a: 0.22927990766872725
    psi_m: 2.57715189668367e-10
    psi_a: 2.7130196847368464
    psi_0: -0.08726646008410553
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.2617993866429349
    theta_A_0: 0.7853960956320337
    theta_A_a: 1.985496195791076
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.7853981284539826
  x_dot:
  - -0.21613015474139524
  - -5.238417507577133e-16
  - 0.035201636263930566
  Omega:
  - 0.0
  - -3.025155325415864
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.05773614306465494
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 7.207482714685522e-10
    x_dot_mps: 8.57063085169319e-08
    max_scaled_violation: 8.567769849837647e-09
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 300
    wall_s: 226.56
    message: Iteration limit reached
    polished_from: hover_abdomen
    best_start: 0
    finished_starts: 1
    feasible_starts: 1
    total_wall_s: 227.0
    time_limit_reached: false
