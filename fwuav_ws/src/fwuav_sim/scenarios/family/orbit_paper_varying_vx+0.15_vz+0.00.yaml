# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [0.15, 0.0, 0.0] m/s NED); J = 0.071684
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: 0.15825722758262623
  right:
    phi_m: 0.6166263055434785
    phi_K: 0.6645607518502162
    phi_0: -0.07332774923673929
    theta_m: 0.6981317007977318
    theta_C: 2.7129664201215884
    theta_0: 0.17012746990465205
    theta_a: 0.20833736276830686
    psi_m: 0.0
    psi_a: 2.7130188889584117
    psi_0: -0.07462235156283038
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.2617993877991494
    theta_A_0: 0.26703537710964964
    theta_A_a: 2.0756410073121656
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.7503303506710468
  x_dot:
  - -0.030307321079642596
  - 0.0
  - -0.07363624779726045
  Omega:
  - 0.0
  - -4.278247902466978
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.0716835573076621
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 5.70222595317122e-14
    x_dot_mps: 1.6862928551559233e-12
    max_scaled_violation: 1.5757568860852446e-13
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 5.70222595317122e-14
    - 2.8709752504381353e-09
    - 1.8694641529645e-09
    x_dot_mps:
    - 1.6862928551559233e-12
    - 6.24420117297148e-08
    - 7.301961890478006e-08
    Omega_radps:
    - 6.195044546860481e-12
    - 8.416864678117975e-06
    - 7.41518248759121e-06
    J:
    - 0.0716835573076621
    - 0.07168663480536025
    - 0.07169204713316374
    J_change: 0.00011843476831376813
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 137
    wall_s: 9.09
    message: Optimization terminated successfully
    continuation_from: hover_abdomen
    steps: 1
    step_mps: 0.05
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - 0.15
  - 0.0
  - 0.0
  displacement_per_period_m:
  - 0.012757771808374547
  - 0.0
  - 0.0
  floquet_multipliers:
    modulus:
    - 9.420098347801888
    - 1.2191263209229823
    - 1.2191263209229823
    - 1.0147507433239822
    - 1.0000000000001328
    - 1.0000000000001328
    - 1.0
    - 0.9999999933422014
    - 0.7902946723978888
    - 0.5644205909314747
    - 0.09959291767273859
    - 0.018905937772764076
    real:
    - 9.420098347801888
    - 0.7278136000816202
    - 0.7278136000816202
    - 1.0147507433239822
    - 1.0000000000001328
    - 1.0000000000001328
    - 1.0
    - 0.9999999933422014
    - 0.7902946723978888
    - 0.5644205909314747
    - 0.09959291767273859
    - 0.018905937772764076
    imag:
    - 0.0
    - 0.9780369880037451
    - -0.9780369880037451
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 9.420098347801888
  power:
    mean_W: 0.004773720945281653
    mean_positive_W: 0.006150338983317357
    mean_positive_W_per_kg: 19.97511849080012
    mean_W_by_joint:
      right_wing: 0.002435182219998221
      left_wing: 0.002435182219998221
      abdomen: -9.664349471478962e-05
  active_bounds:
  - theta_m (upper)
  - psi_m (lower)
  - theta_A_m (upper)
mean_velocity:
- 0.15
- 0.0
- 0.0
