# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [1.2, 0.0, 0.0] m/s NED); J = 0.225589
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: 0.19085832109938822
  right:
    phi_m: 0.5778907806178125
    phi_K: 0.8924002340462279
    phi_0: -0.46791087684428256
    theta_m: 0.489087416003654
    theta_C: 1.0280156922602939
    theta_0: 0.0968379101115176
    theta_a: 0.41647831724245243
    psi_m: 2.193738745298485e-11
    psi_a: 2.482699718274659
    psi_0: -0.07415617376588472
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.2617993877950449
    theta_A_0: 0.20943951024616875
    theta_A_a: 2.950208216465872
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.0
  x_dot:
  - 1.1658489253435989
  - 0.0
  - -0.3218796293190694
  Omega:
  - 0.0
  - 3.0572963583493777
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.2255894244149078
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 1.5938363462965798e-12
    x_dot_mps: 4.9523124615252126e-11
    max_scaled_violation: 3.96607191532894e-12
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 1.5938363462965798e-12
    - 1.1055823684664125e-07
    - 1.3617933127130992e-07
    x_dot_mps:
    - 4.9523124615252126e-11
    - 7.836604117151717e-06
    - 6.618665702754806e-06
    Omega_radps:
    - 2.1591928245358007e-09
    - 0.00046725695664751044
    - 0.00031549010795650645
    J:
    - 0.2255894244149078
    - 0.2255987895993165
    - 0.22560258258331548
    J_change: 5.8327948846845406e-05
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 300
    wall_s: 37.26
    message: Iteration limit reached
    continuation_from: hover_abdomen
    steps: 1
    step_mps: 0.05
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - 1.2
  - 0.0
  - 0.0
  displacement_per_period_m:
  - 0.10206217446699638
  - 0.0
  - 0.0
  floquet_multipliers:
    modulus:
    - 2.2839384110655487
    - 2.2839384110655487
    - 1.4331889037800905
    - 1.0224180275175465
    - 1.000000000001
    - 1.0000000000001394
    - 1.0
    - 0.6205892313473591
    - 0.6205892313473591
    - 0.4770520299858774
    - 0.035008763875133984
    - 0.022069487121269358
    real:
    - 1.4150175761112427
    - 1.4150175761112427
    - 1.4331889037800905
    - 1.0224180275175465
    - 1.000000000001
    - 1.0000000000001394
    - 1.0
    - 0.15724082796354044
    - 0.15724082796354044
    - 0.4770520299858774
    - -0.035008763875133984
    - -0.022069487121269358
    imag:
    - 1.79279109905111
    - -1.79279109905111
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - -0.6003385012521238
    - 0.6003385012521238
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 2.2839384110655487
  power:
    mean_W: 0.005477714775336213
    mean_positive_W: 0.005876315791779186
    mean_positive_W_per_kg: 19.085143851182806
    mean_W_by_joint:
      right_wing: 0.0026623659678116415
      left_wing: 0.002662365967811641
      abdomen: 0.00015298283971292983
  active_bounds:
  - psi_m (lower)
  - theta_A_m (upper)
  - theta_A_0 (lower)
  - theta_B (lower)
mean_velocity:
- 1.2
- 0.0
- 0.0
