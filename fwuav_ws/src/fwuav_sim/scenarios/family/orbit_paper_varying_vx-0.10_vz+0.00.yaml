# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [-0.1, 0.0, 0.0] m/s NED); J = 0.065684
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: 0.19548620025186156
  right:
    phi_m: 0.6634342521319856
    phi_K: 0.8422468460002155
    phi_0: -0.10401951620155575
    theta_m: 0.6981317007124611
    theta_C: 3.0
    theta_0: 0.3148993316185849
    theta_a: 0.2756416346324054
    psi_m: 3.717259871929994e-12
    psi_a: 2.713523102841651
    psi_0: -0.05716908666897567
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.2617993877991494
    theta_A_0: 0.22825577563213442
    theta_A_a: 1.734746966698688
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.7853981633576412
  x_dot:
  - -0.3173313198387303
  - 0.0
  - 0.030927213146060582
  Omega:
  - 0.0
  - -2.2798874320084876
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.06568373468872087
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 3.5447805340430927e-12
    x_dot_mps: 1.1564997457512428e-10
    max_scaled_violation: 1.0346794254711968e-11
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 3.5447805340430927e-12
    - 6.019551552760805e-07
    - 7.044188818443255e-07
    x_dot_mps:
    - 1.1564997457512428e-10
    - 1.9862227628562762e-05
    - 2.3539981596637736e-05
    Omega_radps:
    - 4.375817042046111e-09
    - 0.0006499450143873098
    - 0.0007363621670060105
    J:
    - 0.06568373468872087
    - 0.06571763670215089
    - 0.06571858997017423
    J_change: 0.0005306531612208437
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 300
    wall_s: 61.89
    message: Iteration limit reached
    continuation_from: hover_abdomen
    steps: 1
    step_mps: 0.1
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - -0.1
  - 0.0
  - 0.0
  displacement_per_period_m:
  - -0.008505181205583032
  - 0.0
  - 0.0
  floquet_multipliers:
    modulus:
    - 364.98968341515365
    - 274.40546997794945
    - 1.2562651704188603
    - 1.1351450536437149
    - 1.1351450536437149
    - 1.0000000000001328
    - 1.0000000000000313
    - 1.0
    - 0.9016632908001437
    - 0.48096658093170347
    - 0.17625832095429605
    - 0.01834732926856906
    real:
    - 364.98968341515365
    - -274.40546997794945
    - 1.2562651704188603
    - 0.7060345514701285
    - 0.7060345514701285
    - 1.0000000000001328
    - 1.0000000000000313
    - 1.0
    - 0.9016632908001437
    - 0.48096658093170347
    - 0.17625832095429605
    - 0.01834732926856906
    imag:
    - 0.0
    - 0.0
    - 0.0
    - 0.8888585404563354
    - -0.8888585404563354
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 364.98968341515365
  power:
    mean_W: 0.005044643366782779
    mean_positive_W: 0.007043892071434312
    mean_positive_W_per_kg: 22.877207117357298
    mean_W_by_joint:
      right_wing: 0.0026159455558234334
      left_wing: 0.002615945555823433
      abdomen: -0.0001872477448640869
  active_bounds:
  - theta_m (upper)
  - theta_C (upper)
  - psi_m (lower)
  - theta_A_m (upper)
  - theta_B (upper)
mean_velocity:
- -0.1
- 0.0
- 0.0
