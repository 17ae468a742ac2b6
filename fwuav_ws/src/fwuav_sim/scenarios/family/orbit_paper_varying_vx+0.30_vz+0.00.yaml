# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [0.3, 0.0, 0.0] m/s NED); J = 0.091198
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: -0.0721333515973378
  right:
    phi_m: 0.6134119335127838
    phi_K: 0.846485805881474
    phi_0: 0.02083370947404166
    theta_m: 0.6981317007977318
    theta_C: 2.347333291666292
    theta_0: 0.16658351171320124
    theta_a: 0.2911748796439694
    psi_m: 0.0
    psi_a: 2.7130188889584117
    psi_0: -0.08726646259971642
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.2617993877991494
    theta_A_0: 0.43982297305708795
    theta_A_a: 2.3522162966877724
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.7689450811313757
  x_dot:
  - 0.1550072233380674
  - 0.0
  - -0.15187356091413742
  Omega:
  - 0.0
  - -2.2748577438783038
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.09119804021815103
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 1.2678851036439783e-16
    x_dot_mps: 4.5343662933337264e-15
    max_scaled_violation: 3.7470027081099033e-16
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 1.2678851036439783e-16
    - 8.628864627532229e-09
    - 7.823117231623916e-09
    x_dot_mps:
    - 4.5343662933337264e-15
    - 2.8367518140866105e-07
    - 1.3554063683271776e-07
    Omega_radps:
    - 7.32759294903634e-14
    - 5.237936923307984e-06
    - 2.3671573958772285e-06
    J:
    - 0.09119804021815103
    - 0.09126004306381301
    - 0.09126025771387139
    J_change: 0.0006822240430992714
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 300
    wall_s: 64.5
    message: Iteration limit reached
    continuation_from: hover_abdomen
    steps: 1
    step_mps: 0.05
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - 0.3
  - 0.0
  - 0.0
  displacement_per_period_m:
  - 0.025515543616749094
  - 0.0
  - 0.0
  floquet_multipliers:
    modulus:
    - 6.494375434779788
    - 1.2131116226469276
    - 1.2131116226469276
    - 1.000000000055481
    - 1.0000000000001328
    - 1.0
    - 0.9999999999992654
    - 0.8765631853474882
    - 0.8765631853474882
    - 0.6068852365162715
    - 0.09793539340771966
    - 0.043738043700640036
    real:
    - 6.494375434779788
    - 0.8261561798657848
    - 0.8261561798657848
    - 1.000000000055481
    - 1.0000000000001328
    - 1.0
    - 0.9999999999992654
    - 0.76197348287107
    - 0.76197348287107
    - 0.6068852365162715
    - 0.09793539340771966
    - 0.043738043700640036
    imag:
    - 0.0
    - 0.8883162586999266
    - -0.8883162586999266
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.43331216150468943
    - -0.43331216150468943
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 6.494375434779788
  power:
    mean_W: 0.004579245570013758
    mean_positive_W: 0.0058347430017151175
    mean_positive_W_per_kg: 18.950123422264102
    mean_W_by_joint:
      right_wing: 0.002307346199878604
      left_wing: 0.0023073461998786046
      abdomen: -3.544682974344999e-05
  active_bounds:
  - theta_m (upper)
  - psi_m (lower)
  - psi_0 (lower)
  - theta_A_m (upper)
mean_velocity:
- 0.3
- 0.0
- 0.0
