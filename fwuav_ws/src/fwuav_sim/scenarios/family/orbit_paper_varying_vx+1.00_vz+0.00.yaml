# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [1.0, 0.0, 0.0] m/s NED); J = 0.179208
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: 0.07763896915495933
  right:
    phi_m: 0.5984627209674018
    phi_K: 0.913686241605315
    phi_0: -0.4511996690753238
    theta_m: 0.564626321631312
    theta_C: 1.494632678277581
    theta_0: 0.1710198811431556
    theta_a: 0.27861171771558857
    psi_m: 5.830469448057477e-18
    psi_a: 3.1109065394514777
    psi_0: -0.05195491562496864
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.2617993877991494
    theta_A_0: 0.20943951023931953
    theta_A_a: 3.0470987606874314
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.15673661049243107
  x_dot:
  - 0.9620628359574778
  - 0.0
  - -0.28618255580776614
  Omega:
  - 0.0
  - -0.7324474229075973
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.17920823037879452
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 2.9111088801970282e-12
    x_dot_mps: 9.342174431369054e-11
    max_scaled_violation: 9.062894879008354e-12
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 2.9111088801970282e-12
    - 8.528747765342571e-07
    - 9.53955804325175e-07
    x_dot_mps:
    - 9.342174431369054e-11
    - 1.911876798656863e-05
    - 2.185330970097284e-05
    Omega_radps:
    - 9.018139568440597e-10
    - 0.00039241765605835255
    - 0.00047010154236681867
    J:
    - 0.17920823037879452
    - 0.1792279652766743
    - 0.1792335155387038
    J_change: 0.0001410937424907801
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 300
    wall_s: 24.77
    message: Iteration limit reached
    continuation_from: hover_abdomen
    steps: 1
    step_mps: 0.05
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - 1.0
  - 0.0
  - 0.0
  displacement_per_period_m:
  - 0.08505181205583032
  - 0.0
  - 0.0
  floquet_multipliers:
    modulus:
    - 2.067103244107092
    - 2.067103244107092
    - 1.6198276040168755
    - 1.0000000000001328
    - 1.0
    - 0.9999999999940612
    - 0.99999999998545
    - 0.9705650608882904
    - 0.9705650608882904
    - 0.45060205081943766
    - 0.03403143006994315
    - 0.0021951066458666107
    real:
    - 1.118499115048893
    - 1.118499115048893
    - 1.6198276040168755
    - 1.0000000000001328
    - 1.0
    - 0.9999999999940612
    - 0.99999999998545
    - 0.4153804804317071
    - 0.4153804804317071
    - 0.45060205081943766
    - 0.03403143006994315
    - 0.0021951066458666107
    imag:
    - 1.7383542652270008
    - -1.7383542652270008
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - -0.8771861797209388
    - 0.8771861797209388
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 2.067103244107092
  power:
    mean_W: 0.005103769216913706
    mean_positive_W: 0.005642404269481821
    mean_positive_W_per_kg: 18.325444200980254
    mean_W_by_joint:
      right_wing: 0.0024725767588745762
      left_wing: 0.0024725767588745762
      abdomen: 0.00015861569916455354
  active_bounds:
  - psi_m (lower)
  - theta_A_m (upper)
  - theta_A_0 (lower)
mean_velocity:
- 1.0
- 0.0
- 0.0
