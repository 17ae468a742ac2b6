# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [-0.5, 0.0, 0.0] m/s NED); J = 0.151842
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: 0.6283185307179586
  right:
    phi_m: 0.6961101473578577
    phi_K: 0.95
    phi_0: -0.03510542392835713
    theta_m: 0.6981317007977318
    theta_C: 2.100300309776937
    theta_0: 0.416866050399768
    theta_a: 0.5331837321974967
    psi_m: 1.273348224500095e-17
    psi_a: 2.4602007931437146
    psi_0: -0.08726646259971645
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.2617993877991494
    theta_A_0: 0.5162350883958657
    theta_A_a: 1.5334196814799717
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.7853981633974483
  x_dot:
  - -0.6255081744647013
  - 0.0
  - 0.2366805124607534
  Omega:
  - 0.0
  - -2.0480778623529936
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.15184200645911813
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 1.61416498038226e-09
    x_dot_mps: 3.1853910059828915e-08
    max_scaled_violation: 3.182895946807207e-09
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 1.61416498038226e-09
    - 5.1664048341098415e-08
    - 4.627124532514098e-08
    x_dot_mps:
    - 3.1853910059828915e-08
    - 5.246171659961043e-06
    - 3.6402906239377956e-06
    Omega_radps:
    - 1.4839323543291982e-06
    - 0.00026271166995694983
    - 0.0001816641489864601
    J:
    - 0.15184200645911813
    - 0.1518617136370557
    - 0.15186160855744474
    J_change: 0.00012978739149411346
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 300
    wall_s: 47.38
    message: Iteration limit reached
    continuation_from: hover_abdomen
    steps: 3
    step_mps: 0.1
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - -0.5
  - 0.0
  - 0.0
  displacement_per_period_m:
  - -0.04252590602791516
  - 0.0
  - 0.0
  floquet_multipliers:
    modulus:
    - 28.151111477059544
    - 1.8533014061857245
    - 1.0000000605371124
    - 1.0
    - 0.999999999999916
    - 0.9999999999975306
    - 0.944802410269439
    - 0.944802410269439
    - 0.623668591808679
    - 0.26992935385848243
    - 0.19329145562345681
    - 0.025639831079835272
    real:
    - 28.151111477059544
    - 1.8533014061857245
    - 1.0000000605371124
    - 1.0
    - 0.999999999999916
    - 0.9999999999975306
    - 0.6468039544476584
    - 0.6468039544476584
    - 0.623668591808679
    - 0.26992935385848243
    - 0.19329145562345681
    - 0.025639831079835272
    imag:
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - -0.6886916864329152
    - 0.6886916864329152
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 28.151111477059544
  power:
    mean_W: 0.004923771603119901
    mean_positive_W: 0.006522260282066116
    mean_positive_W_per_kg: 21.18304735974705
    mean_W_by_joint:
      right_wing: 0.0026068594235618137
      left_wing: 0.0026068594235618137
      abdomen: -0.00028994724400372655
  active_bounds:
  - beta (upper)
  - phi_K (upper)
  - theta_m (upper)
  - psi_m (lower)
  - psi_0 (lower)
  - theta_A_m (upper)
  - theta_B (upper)
mean_velocity:
- -0.5
- 0.0
- 0.0
