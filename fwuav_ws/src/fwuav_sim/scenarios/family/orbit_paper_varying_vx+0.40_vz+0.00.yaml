# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [0.4, 0.0, 0.0] m/s NED); J = 0.098837
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: -0.276336874080674
  right:
    phi_m: 0.6126517435948035
    phi_K: 0.8977928392183276
    phi_0: 0.03948589709405177
    theta_m: 0.6981317007977318
    theta_C: 1.747533291667185
    theta_0: 0.20711201875589375
    theta_a: 0.4585419019559422
    psi_m: 4.595149628513387e-19
    psi_a: 2.7130188889584117
    psi_0: -0.08726646259971647
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.2617993877991494
    theta_A_0: 0.346708978723486
    theta_A_a: 2.672435326107441
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.7853981631630053
  x_dot:
  - 0.2623428588183609
  - 0.0
  - -0.1954811295782298
  Omega:
  - 0.0
  - -0.8558428743381816
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.09883725586889387
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 1.0238118715418976e-13
    x_dot_mps: 3.6142600310519833e-12
    max_scaled_violation: 3.514355473299702e-13
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 1.0238118715418976e-13
    - 8.057467345132485e-09
    - 1.577512500442614e-08
    x_dot_mps:
    - 3.6142600310519833e-12
    - 6.09561395008348e-07
    - 4.236802312599138e-07
    Omega_radps:
    - 1.803435181462826e-11
    - 1.0192196940317366e-05
    - 5.87084594416698e-06
    J:
    - 0.09883725586889387
    - 0.09888145225071703
    - 0.09888146305937606
    J_change: 0.0004472725400311618
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 86
    wall_s: 11.64
    message: Optimization terminated successfully
    continuation_from: hover_abdomen
    steps: 1
    step_mps: 0.05
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - 0.4
  - 0.0
  - 0.0
  displacement_per_period_m:
  - 0.03402072482233213
  - 0.0
  - 0.0
  floquet_multipliers:
    modulus:
    - 5.4981794605960035
    - 1.2233936967002805
    - 1.2233936967002805
    - 1.000000000001
    - 1.0000000000001328
    - 1.0
    - 0.9939607330471323
    - 0.8494268273452388
    - 0.8494268273452388
    - 0.6486407975278525
    - 0.08610915553648402
    - 0.03920437870524839
    real:
    - 5.4981794605960035
    - 0.9065448429761991
    - 0.9065448429761991
    - 1.000000000001
    - 1.0000000000001328
    - 1.0
    - 0.9939607330471323
    - 0.6958365567217302
    - 0.6958365567217302
    - 0.6486407975278525
    - 0.08610915553648402
    - 0.03920437870524839
    imag:
    - 0.0
    - 0.8215038556204325
    - -0.8215038556204325
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.48717288650277374
    - -0.48717288650277374
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 5.4981794605960035
  power:
    mean_W: 0.00478450042771954
    mean_positive_W: 0.005820898348742637
    mean_positive_W_per_kg: 18.905158651323926
    mean_W_by_joint:
      right_wing: 0.0023678191106539085
      left_wing: 0.0023678191106539085
      abdomen: 4.886220641172271e-05
  active_bounds:
  - theta_m (upper)
  - psi_m (lower)
  - psi_0 (lower)
  - theta_A_m (upper)
  - theta_B (upper)
mean_velocity:
- 0.4
- 0.0
- 0.0
