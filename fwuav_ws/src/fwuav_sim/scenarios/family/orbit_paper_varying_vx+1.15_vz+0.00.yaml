# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [1.15, 0.0, 0.0] m/s NED); J = 0.210882
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: 0.18112716321409966
  right:
    phi_m: 0.5712496397800726
    phi_K: 0.9014553197171548
    phi_0: -0.4175141467651371
    theta_m: 0.5212815753793796
    theta_C: 1.1253326633796439
    theta_0: 0.09713027711567021
    theta_a: 0.4591622314230218
    psi_m: 4.749517535790908e-06
    psi_a: 2.4826854454079883
    psi_0: -0.08112840361461755
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.2617993877991494
    theta_A_0: 0.20943951023931956
    theta_A_a: 3.0147542649454255
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 2.678396734635751e-18
  x_dot:
  - 1.1139845756074462
  - 0.0
  - -0.3141779269024676
  Omega:
  - 0.0
  - 2.057397537801373
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.210881891051222
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 8.650070951381248e-15
    x_dot_mps: 9.162293533050094e-14
    max_scaled_violation: 1.1574297076322181e-14
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 8.650070951381248e-15
    - 3.5493527291331225e-07
    - 3.24131418577084e-07
    x_dot_mps:
    - 9.162293533050094e-14
    - 6.924665206092795e-06
    - 7.007232926493404e-06
    Omega_radps:
    - 1.157429710284891e-11
    - 0.00017502437899308276
    - 0.000188483215331825
    J:
    - 0.210881891051222
    - 0.21089584458618355
    - 0.2108989213482903
    J_change: 8.075751304875696e-05
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 191
    wall_s: 17.58
    message: Optimization terminated successfully
    continuation_from: hover_abdomen
    steps: 1
    step_mps: 0.05
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - 1.15
  - 0.0
  - 0.0
  displacement_per_period_m:
  - 0.09780958386420485
  - 0.0
  - 0.0
  floquet_multipliers:
    modulus:
    - 2.104748908186132
    - 2.104748908186132
    - 1.1246882793207595
    - 1.0000000000156763
    - 1.000000000001
    - 1.0000000000001328
    - 1.0
    - 0.9828390215511466
    - 0.9828390215511466
    - 0.45701049033554947
    - 0.026940103974221346
    - 0.0011011123497191874
    real:
    - 1.3251113316581733
    - 1.3251113316581733
    - 1.1246882793207595
    - 1.0000000000156763
    - 1.000000000001
    - 1.0000000000001328
    - 1.0
    - 0.341490782157565
    - 0.341490782157565
    - 0.45701049033554947
    - 0.026940103974221346
    - 0.0011011123497191874
    imag:
    - 1.635251639724546
    - -1.635251639724546
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.9216054405140139
    - -0.9216054405140139
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 2.104748908186132
  power:
    mean_W: 0.00518442865273888
    mean_positive_W: 0.005612748635577999
    mean_positive_W_per_kg: 18.229128403955826
    mean_W_by_joint:
      right_wing: 0.0025094994162648695
      left_wing: 0.002509499416264869
      abdomen: 0.00016542982020914155
  active_bounds:
  - psi_m (lower)
  - theta_A_m (upper)
  - theta_A_0 (lower)
  - theta_B (lower)
mean_velocity:
- 1.15
- 0.0
- 0.0
