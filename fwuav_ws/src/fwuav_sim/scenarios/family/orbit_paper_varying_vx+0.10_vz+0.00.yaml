# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [0.1, 0.0, 0.0] m/s NED); J = 0.067428
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: 0.16304613931978482
  right:
    phi_m: 0.6385157077134646
    phi_K: 0.7594607518502162
    phi_0: -0.13665961593020756
    theta_m: 0.6981316980130703
    theta_C: 2.696436766905534
    theta_0: 0.2748472250243118
    theta_a: 0.2345127646027982
    psi_m: 9.047100328379561e-10
    psi_a: 2.7130184888300706
    psi_0: -0.057169059042887084
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.26179938779575734
    theta_A_0: 0.2094395117938371
    theta_A_a: 2.0448676807209085
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.671790534331302
  x_dot:
  - -0.09133386973636073
  - 0.0
  - -0.06275943467875937
  Omega:
  - 0.0
  - -3.2782479024669784
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.06742787368848614
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 8.565899221527105e-10
    x_dot_mps: 5.426591134645441e-09
    max_scaled_violation: 4.186759659852157e-09
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 8.565899221527105e-10
    - 6.54466203255201e-08
    - 6.33087524961309e-08
    x_dot_mps:
    - 5.426591134645441e-09
    - 2.198894847696759e-06
    - 2.1837069229341285e-06
    Omega_radps:
    - 4.186759659852157e-06
    - 8.742834852082382e-05
    - 9.376227131374648e-05
    J:
    - 0.06742787368848614
    - 0.06743900791687696
    - 0.06744093958811896
    J_change: 0.00019377594039496373
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 300
    wall_s: 27.92
    message: Iteration limit reached
    continuation_from: hover_abdomen
    steps: 1
    step_mps: 0.05
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - 0.1
  - 0.0
  - 0.0
  displacement_per_period_m:
  - 0.008505181205583032
  - 0.0
  - 0.0
  floquet_multipliers:
    modulus:
    - 42.10695363892752
    - 4.163609555992551
    - 1.0000000000001328
    - 1.0
    - 0.999999999999916
    - 0.9736505436507407
    - 0.9736505436507407
    - 0.9240351137299943
    - 0.23972215291241786
    - 0.23972215291241786
    - 0.025612183156903546
    - 0.020981031835255987
    real:
    - 42.10695363892752
    - 4.163609555992551
    - 1.0000000000001328
    - 1.0
    - 0.999999999999916
    - 0.9142038937454267
    - 0.9142038937454267
    - 0.9240351137299943
    - 0.17001361932357392
    - 0.17001361932357392
    - 0.025612183156903546
    - 0.020981031835255987
    imag:
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.33500242060630486
    - -0.33500242060630486
    - 0.0
    - 0.16900319476703257
    - -0.16900319476703257
    - 0.0
    - 0.0
    largest_modulus: 42.10695363892752
  power:
    mean_W: 0.004977613016115881
    mean_positive_W: 0.00645006127308877
    mean_positive_W_per_kg: 20.948558860307795
    mean_W_by_joint:
      right_wing: 0.0025371775503715264
      left_wing: 0.002537177550371526
      abdomen: -9.674208462717127e-05
  active_bounds:
  - theta_m (upper)
  - psi_m (lower)
  - theta_A_m (upper)
  - theta_A_0 (lower)
mean_velocity:
- 0.1
- 0.0
- 0.0
