# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [0.75, 0.0, 0.0] m/s NED); J = 0.137526
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: -0.020899273347748652
  right:
    phi_m: 0.5604370892774799
    phi_K: 0.8998891133469261
    phi_0: -0.14062456554336286
    theta_m: 0.6981317007977318
    theta_C: 1.4644732843183543
    theta_0: 0.03154705714169926
    theta_a: 0.4085392367598747
    psi_m: 1.9790039968781508e-18
    psi_a: 2.8167421319005723
    psi_0: -0.08726646259971647
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.2617993877991494
    theta_A_0: 0.20943951023931953
    theta_A_a: 3.075366082941711
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.4533786408309892
  x_dot:
  - 0.6710040229562921
  - 0.0
  - -0.24704633033786927
  Omega:
  - 0.0
  - -2.106968368298191
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.13752629462739685
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 2.2233711974247385e-16
    x_dot_mps: 8.885798919719455e-16
    max_scaled_violation: 2.220446049250313e-16
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 2.2233711974247385e-16
    - 4.9400098885622945e-08
    - 6.361269289039756e-08
    x_dot_mps:
    - 8.885798919719455e-16
    - 9.66569016362109e-07
    - 5.272791917481941e-07
    Omega_radps:
    - 2.26588063657079e-14
    - 1.545688944837309e-05
    - 1.1018889183755931e-05
    J:
    - 0.13752629462739685
    - 0.13755783465585397
    - 0.13755874771049326
    J_change: 0.00023597729571884688
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 153
    wall_s: 14.46
    message: Optimization terminated successfully
    continuation_from: hover_abdomen
    steps: 1
    step_mps: 0.05
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - 0.75
  - 0.0
  - 0.0
  displacement_per_period_m:
  - 0.06378885904187273
  - 0.0
  - 0.0
  floquet_multipliers:
    modulus:
    - 3.1037059952147215
    - 1.5316076477785416
    - 1.5316076477785416
    - 1.000000000001
    - 1.0
    - 0.999999999999916
    - 0.9999999999845279
    - 0.8358666322839541
    - 0.8358666322839541
    - 0.43925472552757133
    - 0.06713754299212171
    - 0.03768169476686876
    real:
    - 3.1037059952147215
    - 0.8420701088715261
    - 0.8420701088715261
    - 1.000000000001
    - 1.0
    - 0.999999999999916
    - 0.9999999999845279
    - 0.43550081761002624
    - 0.43550081761002624
    - 0.43925472552757133
    - 0.06713754299212171
    - 0.03768169476686876
    imag:
    - 0.0
    - 1.279351366309824
    - -1.279351366309824
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - -0.713450814581298
    - 0.713450814581298
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 3.1037059952147215
  power:
    mean_W: 0.0038998925242646047
    mean_positive_W: 0.004597988521855558
    mean_positive_W_per_kg: 14.933382662733218
    mean_W_by_joint:
      right_wing: 0.0018684714161142037
      left_wing: 0.001868471416114204
      abdomen: 0.00016294969203619692
  active_bounds:
  - theta_m (upper)
  - psi_m (lower)
  - psi_0 (lower)
  - theta_A_m (upper)
  - theta_A_0 (lower)
mean_velocity:
- 0.75
- 0.0
- 0.0
