# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [-0.25, 0.0, 0.0] m/s NED); J = 0.094670
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: 0.39918635935196767
  right:
    phi_m: 0.6549725407646946
    phi_K: 0.8134434861020696
    phi_0: -0.07691918219403229
    theta_m: 0.6981317007977318
    theta_C: 2.9999999995485904
    theta_0: 0.3051686488820132
    theta_a: 0.29689571024718686
    psi_m: 8.63443663099376e-22
    psi_a: 2.4611730656675737
    psi_0: -0.08726646259971647
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.26179938779822415
    theta_A_0: 0.3434474924484277
    theta_A_a: 1.8290386195949389
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.7853981616136715
  x_dot:
  - -0.45671861913987327
  - 0.0
  - 0.13079222383266007
  Omega:
  - 0.0
  - -3.847304186387672
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.09467012492303306
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 1.3333564108521032e-13
    x_dot_mps: 4.3454218853963365e-12
    max_scaled_violation: 4.340028336713431e-13
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 1.3333564108521032e-13
    - 9.77287557553823e-08
    - 2.7234575940573947e-07
    x_dot_mps:
    - 4.3454218853963365e-12
    - 5.649826735604912e-06
    - 1.019003919195438e-05
    Omega_radps:
    - 1.8646062471913035e-10
    - 0.00011388077509311145
    - 0.00043997618188651444
    J:
    - 0.09467012492303306
    - 0.09470829391075003
    - 0.09470865810858943
    J_change: 0.0004070258234865194
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 144
    wall_s: 24.57
    message: Optimization terminated successfully
    continuation_from: hover_abdomen
    steps: 3
    step_mps: 0.1
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - -0.25
  - 0.0
  - 0.0
  displacement_per_period_m:
  - -0.02126295301395758
  - 0.0
  - 0.0
  floquet_multipliers:
    modulus:
    - 73.57501196476366
    - 34.91188093577813
    - 1.282288997577869
    - 1.129587741553589
    - 1.129587741553589
    - 1.0000000000001328
    - 1.0
    - 0.9999999999992654
    - 0.9370299993058022
    - 0.4785076989466244
    - 0.12915731988187226
    - 0.04488975569542721
    real:
    - 73.57501196476366
    - -34.91188093577813
    - 1.282288997577869
    - 0.472843368350917
    - 0.472843368350917
    - 1.0000000000001328
    - 1.0
    - 0.9999999999992654
    - 0.9370299993058022
    - 0.4785076989466244
    - 0.12915731988187226
    - 0.04488975569542721
    imag:
    - 0.0
    - 0.0
    - 0.0
    - 1.0258594518133062
    - -1.0258594518133062
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 73.57501196476366
  power:
    mean_W: 0.004917441396900112
    mean_positive_W: 0.006902428934944198
    mean_positive_W_per_kg: 22.41776204918544
    mean_W_by_joint:
      right_wing: 0.002557343735416636
      left_wing: 0.002557343735416636
      abdomen: -0.00019724607393315993
  active_bounds:
  - theta_m (upper)
  - theta_C (upper)
  - psi_m (lower)
  - psi_0 (lower)
  - theta_A_m (upper)
  - theta_B (upper)
mean_velocity:
- -0.25
- 0.0
- 0.0
