# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [1.4, 0.0, 0.0] m/s NED); J = 0.302487
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: 0.17452374436157847
  right:
    phi_m: 0.5862471283087307
    phi_K: 0.8819364042198314
    phi_0: -0.44982125710167015
    theta_m: 0.44715515496495584
    theta_C: 1.0497650660451432
    theta_0: 0.022072173953924794
    theta_a: 0.46772646928058104
    psi_m: 8.976024888210266e-22
    psi_a: 2.749002622949141
    psi_0: -0.07725411919190894
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.2595458559499135
    theta_A_0: 0.22724744095496807
    theta_A_a: 3.0504289623866327
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.007944707866613337
  x_dot:
  - 1.369704429501254
  - 0.0
  - -0.363281296095019
  Omega:
  - 0.0
  - 3.803396968656798
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.30248743722316324
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 3.6357642572580116e-15
    x_dot_mps: 9.161568569381495e-14
    max_scaled_violation: 7.321920847402908e-15
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 3.6357642572580116e-15
    - 5.802901265014982e-07
    - 5.268694104126235e-07
    x_dot_mps:
    - 9.161568569381495e-14
    - 8.075886897887144e-06
    - 6.311996247359433e-06
    Omega_radps:
    - 5.069278390471315e-12
    - 6.898562825163879e-05
    - 0.0001286271564491237
    J:
    - 0.30248743722316324
    - 0.3024976944353536
    - 0.30250149712637503
    J_change: 4.648094922838401e-05
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 160
    wall_s: 18.25
    message: Optimization terminated successfully
    continuation_from: hover_abdomen
    steps: 1
    step_mps: 0.05
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - 1.4
  - 0.0
  - 0.0
  displacement_per_period_m:
  - 0.11907253687816244
  - 0.0
  - 0.0
  floquet_multipliers:
    modulus:
    - 10.183737285325899
    - 2.9982274214091027
    - 2.9982274214091027
    - 1.0479753439148418
    - 1.000000000001
    - 1.0000000000001328
    - 1.0
    - 0.9240586616848466
    - 0.9240586616848466
    - 0.4972312943640947
    - 0.1430197631135693
    - 0.003132987682170852
    real:
    - -10.183737285325899
    - 1.0763302320085197
    - 1.0763302320085197
    - 1.0479753439148418
    - 1.000000000001
    - 1.0000000000001328
    - 1.0
    - 0.7728485465033507
    - 0.7728485465033507
    - 0.4972312943640947
    - -0.1430197631135693
    - 0.003132987682170852
    imag:
    - 0.0
    - 2.798371115873297
    - -2.798371115873297
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - -0.506546675443091
    - 0.506546675443091
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 10.183737285325899
  power:
    mean_W: 0.006142210936095027
    mean_positive_W: 0.00649322191220771
    mean_positive_W_per_kg: 21.088736317660636
    mean_W_by_joint:
      right_wing: 0.0029814884001015973
      left_wing: 0.0029814884001015973
      abdomen: 0.00017923413589183295
  active_bounds:
  - psi_m (lower)
mean_velocity:
- 1.4
- 0.0
- 0.0
