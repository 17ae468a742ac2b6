# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [1.3, 0.0, 0.0] m/s NED); J = 0.261417
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: 0.16121110601135794
  right:
    phi_m: 0.5807621529972973
    phi_K: 0.8883856056699153
    phi_0: -0.46312355578740416
    theta_m: 0.4540402688198708
    theta_C: 1.0878993621252346
    theta_0: 0.0744086780311916
    theta_a: 0.44661527218938285
    psi_m: 2.2548255894298105e-13
    psi_a: 2.315423086646233
    psi_0: -0.08260728751450717
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.26092159284070887
    theta_A_0: 0.228642997245196
    theta_A_a: 2.9960304774775346
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.00427550822057325
  x_dot:
  - 1.2675772635723344
  - 0.0
  - -0.3436413189553251
  Omega:
  - 0.0
  - 3.502489850539797
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.26141691711306214
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 3.042952049217931e-12
    x_dot_mps: 1.2945354232486187e-10
    max_scaled_violation: 1.1581113845693381e-11
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 3.042952049217931e-12
    - 1.3154173246803264e-07
    - 6.768710725691638e-08
    x_dot_mps:
    - 1.2945354232486187e-10
    - 6.315461535600674e-06
    - 1.0310778006285024e-06
    Omega_radps:
    - 8.774651227838696e-09
    - 0.0002757655705454276
    - 0.00010992871573645147
    J:
    - 0.26141691711306214
    - 0.2614270245888552
    - 0.2614305891914309
    J_change: 5.2299899026285676e-05
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 300
    wall_s: 30.57
    message: Iteration limit reached
    continuation_from: hover_abdomen
    steps: 1
    step_mps: 0.05
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - 1.3
  - 0.0
  - 0.0
  displacement_per_period_m:
  - 0.11056735567257941
  - 0.0
  - 0.0
  floquet_multipliers:
    modulus:
    - 60.403839109866915
    - 8.696992176025546
    - 2.156390781345852
    - 1.1408765792311364
    - 1.1408765792311364
    - 1.0456769396276053
    - 1.0000000000001328
    - 1.0
    - 0.9999999999940612
    - 0.5429025428492247
    - 0.17185065327444882
    - 0.005652496117290127
    real:
    - 60.403839109866915
    - -8.696992176025546
    - 2.156390781345852
    - 0.9453837426084272
    - 0.9453837426084272
    - 1.0456769396276053
    - 1.0000000000001328
    - 1.0
    - 0.9999999999940612
    - 0.5429025428492247
    - 0.17185065327444882
    - 0.005652496117290127
    imag:
    - 0.0
    - 0.0
    - 0.0
    - 0.6386305256169819
    - -0.6386305256169819
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 60.403839109866915
  power:
    mean_W: 0.005845863271179317
    mean_positive_W: 0.006221422035229166
    mean_positive_W_per_kg: 20.205982576255817
    mean_W_by_joint:
      right_wing: 0.0028408730963934464
      left_wing: 0.0028408730963934464
      abdomen: 0.00016411707839242385
  active_bounds:
  - psi_m (lower)
mean_velocity:
- 1.3
- 0.0
- 0.0
