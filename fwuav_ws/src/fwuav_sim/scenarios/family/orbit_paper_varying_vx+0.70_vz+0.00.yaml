# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [0.7, 0.0, 0.0] m/s NED); J = 0.130362
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: -0.09595558537233081
  right:
    phi_m: 0.5677509314137106
    phi_K: 0.917594988863686
    phi_0: -0.10050855428774565
    theta_m: 0.6981317007977318
    theta_C: 1.7003812626811616
    theta_0: 0.04606483338484794
    theta_a: 0.4520289292858624
    psi_m: 1.594005344745585e-20
    psi_a: 2.8167421319005723
    psi_0: -0.08726646206616055
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.2617993793085003
    theta_A_0: 0.20943951023931953
    theta_A_a: 3.0189171583143635
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.531918457170734
  x_dot:
  - 0.6093643867606149
  - 0.0
  - -0.24281236947709472
  Omega:
  - 0.0
  - -1.274445556971182
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.13036217059781
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 4.892778172368711e-12
    x_dot_mps: 1.595035443752559e-10
    max_scaled_violation: 1.4819356852768805e-11
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 4.892778172368711e-12
    - 2.0834316695442748e-08
    - 3.6207830132772502e-09
    x_dot_mps:
    - 1.595035443752559e-10
    - 9.432637263603997e-07
    - 3.6697206999537933e-07
    Omega_radps:
    - 5.448143269859454e-09
    - 6.600280895829869e-06
    - 5.352519471424344e-06
    J:
    - 0.13036217059781
    - 0.13039126954482133
    - 0.13039298578511074
    J_change: 0.00023638136093804434
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 300
    wall_s: 26.19
    message: Iteration limit reached
    continuation_from: hover_abdomen
    steps: 1
    step_mps: 0.05
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - 0.7
  - 0.0
  - 0.0
  displacement_per_period_m:
  - 0.05953626843908122
  - 0.0
  - 0.0
  floquet_multipliers:
    modulus:
    - 3.828303014006269
    - 1.6900653243221404
    - 1.6900653243221404
    - 1.0000000000041893
    - 1.0
    - 0.9999999999999125
    - 0.9999999999975306
    - 0.8254986601955286
    - 0.8254986601955286
    - 0.44587929339702853
    - 0.17004748953356205
    - 0.04680092099940419
    real:
    - 3.828303014006269
    - 1.202833712934348
    - 1.202833712934348
    - 1.0000000000041893
    - 1.0
    - 0.9999999999999125
    - 0.9999999999975306
    - 0.4933775056021775
    - 0.4933775056021775
    - 0.44587929339702853
    - 0.17004748953356205
    - 0.04680092099940419
    imag:
    - 0.0
    - 1.187228646682968
    - -1.187228646682968
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.6618358368586474
    - -0.6618358368586474
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 3.828303014006269
  power:
    mean_W: 0.003965941318691881
    mean_positive_W: 0.004826992173576549
    mean_positive_W_per_kg: 15.67714249294105
    mean_W_by_joint:
      right_wing: 0.0019103405793395192
      left_wing: 0.0019103405793395192
      abdomen: 0.0001452601600128426
  active_bounds:
  - theta_m (upper)
  - psi_m (lower)
  - psi_0 (lower)
  - theta_A_m (upper)
  - theta_A_0 (lower)
mean_velocity:
- 0.7
- 0.0
- 0.0
