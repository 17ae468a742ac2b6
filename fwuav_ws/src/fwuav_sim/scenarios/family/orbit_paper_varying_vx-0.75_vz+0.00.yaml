# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [-0.75, 0.0, 0.0] m/s NED); J = 0.232713
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: 0.6283185307179582
  right:
    phi_m: 0.7514799610441225
    phi_K: 0.9499523756142663
    phi_0: -0.003127104916743044
    theta_m: 0.6981317007977318
    theta_C: 2.449727499684055
    theta_0: 0.5235987755982988
    theta_a: 0.4138245922839085
    psi_m: 0.0
    psi_a: 2.4513930579576524
    psi_0: -0.08726646259971647
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.26179938779914935
    theta_A_0: 0.6890213988977771
    theta_A_a: 1.1912301690848432
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.7853981633974483
  x_dot:
  - -0.8355266059649169
  - 0.0
  - 0.2473511259506189
  Omega:
  - 0.0
  - -4.878904436142035
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.23271281766843077
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 1.38188931315552e-16
    x_dot_mps: 2.6391284276893738e-15
    max_scaled_violation: 2.636779683484747e-16
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 1.38188931315552e-16
    - 1.0710016390338158e-08
    - 4.86177796109706e-08
    x_dot_mps:
    - 2.6391284276893738e-15
    - 2.650039428826416e-06
    - 8.039225584567892e-07
    Omega_radps:
    - 1.341624878383692e-14
    - 6.486720368581445e-05
    - 9.526982944141338e-05
    J:
    - 0.23271281766843077
    - 0.23279336522967758
    - 0.23280220306138072
    J_change: 0.00038410171749673046
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 30
    wall_s: 3.96
    message: Optimization terminated successfully
    continuation_from: hover_abdomen
    steps: 3
    step_mps: 0.1
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - -0.75
  - 0.0
  - 0.0
  displacement_per_period_m:
  - -0.06378885904187273
  - 0.0
  - 0.0
  floquet_multipliers:
    modulus:
    - 26.37670945875117
    - 2.0885810615215217
    - 1.0000000000188038
    - 1.0000000000001328
    - 1.0
    - 0.9999999999940612
    - 0.7939725613260938
    - 0.7939725613260938
    - 0.6230259166254893
    - 0.2271142013769483
    - 0.2271142013769483
    - 0.04494161252959512
    real:
    - 26.37670945875117
    - 2.0885810615215217
    - 1.0000000000188038
    - 1.0000000000001328
    - 1.0
    - 0.9999999999940612
    - 0.6370506351970961
    - 0.6370506351970961
    - 0.6230259166254893
    - 0.15148723068130754
    - 0.15148723068130754
    - 0.04494161252959512
    imag:
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - -0.47387647792826154
    - 0.47387647792826154
    - 0.0
    - 0.16921134538675986
    - -0.16921134538675986
    - 0.0
    largest_modulus: 26.37670945875117
  power:
    mean_W: 0.004812180836891902
    mean_positive_W: 0.006765627474389018
    mean_positive_W_per_kg: 21.973457208148808
    mean_W_by_joint:
      right_wing: 0.0025786108703141474
      left_wing: 0.0025786108703141483
      abdomen: -0.0003450409037363939
  active_bounds:
  - beta (upper)
  - phi_K (upper)
  - theta_m (upper)
  - theta_0 (upper)
  - psi_m (lower)
  - psi_0 (lower)
  - theta_A_m (upper)
  - theta_B (upper)
mean_velocity:
- -0.75
- 0.0
- 0.0
