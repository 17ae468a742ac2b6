# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [1.45, 0.0, 0.0] m/s NED); J = 0.325240
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: 0.19135845995646883
  right:
    phi_m: 0.5862471290661028
    phi_K: 0.8658678798289847
    phi_0: -0.42764397353485156
    theta_m: 0.44149477148842936
    theta_C: 1.0597614040451528
    theta_0: -0.00932710948917561
    theta_a: 0.48698070485498995
    psi_m: 0.0
    psi_a: 3.1415926331280706
    psi_0: -0.08062767577658832
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.2617993877991494
    theta_A_0: 0.2277628792730476
    theta_A_a: 3.0653679800022924
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.00034996401465448284
  x_dot:
  - 1.4194697436164856
  - 0.0
  - -0.37193886000385085
  Omega:
  - 0.0
  - 3.8065348376289503
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.32523956482687966
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 5.4483345484980115e-12
    x_dot_mps: 1.777655056083088e-10
    max_scaled_violation: 1.3402079446223071e-11
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 5.4483345484980115e-12
    - 1.6612466736870195e-07
    - 4.4890718059368186e-08
    x_dot_mps:
    - 1.777655056083088e-10
    - 3.1715893962863144e-06
    - 1.654122984288125e-06
    Omega_radps:
    - 6.589062628847903e-09
    - 8.578357463040476e-06
    - 6.200183206006571e-05
    J:
    - 0.32523956482687966
    - 0.32524686627897215
    - 0.32525155332595557
    J_change: 3.68605187449791e-05
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 300
    wall_s: 32.82
    message: Iteration limit reached
    continuation_from: hover_abdomen
    steps: 1
    step_mps: 0.05
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - 1.45
  - 0.0
  - 0.0
  displacement_per_period_m:
  - 0.12332512748095395
  - 0.0
  - 0.0
  floquet_multipliers:
    modulus:
    - 6.45717533494795
    - 3.7936533787020426
    - 3.7936533787020426
    - 1.401994927349525
    - 1.090175281861135
    - 1.000000000001
    - 1.0000000000001328
    - 1.0
    - 0.6113630479710254
    - 0.49140587546234904
    - 0.18497454453168263
    - 0.010600922486662305
    real:
    - -6.45717533494795
    - 0.8957065611425794
    - 0.8957065611425794
    - 1.401994927349525
    - 1.090175281861135
    - 1.000000000001
    - 1.0000000000001328
    - 1.0
    - 0.6113630479710254
    - 0.49140587546234904
    - -0.18497454453168263
    - 0.010600922486662305
    imag:
    - 0.0
    - 3.686396033263865
    - -3.686396033263865
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 6.45717533494795
  power:
    mean_W: 0.006281981752981749
    mean_positive_W: 0.006622773739114022
    mean_positive_W_per_kg: 21.509495742494387
    mean_W_by_joint:
      right_wing: 0.003046025452075909
      left_wing: 0.0030460254520759105
      abdomen: 0.00018993084882992995
  active_bounds:
  - psi_m (lower)
  - psi_a (upper)
  - theta_A_m (upper)
mean_velocity:
- 1.45
- 0.0
- 0.0
