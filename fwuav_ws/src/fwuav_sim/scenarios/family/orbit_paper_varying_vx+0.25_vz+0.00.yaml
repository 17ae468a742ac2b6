# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [0.25, 0.0, 0.0] m/s NED); J = 0.085429
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: 0.02996840964433048
  right:
    phi_m: 0.6112347819869629
    phi_K: 0.7806622253788358
    phi_0: -0.0036118844142576244
    theta_m: 0.6981317007977318
    theta_C: 2.6472332545882526
    theta_0: 0.13023918486714467
    theta_a: 0.24261478590297425
    psi_m: 0.0
    psi_a: 2.7130188889584117
    psi_0: -0.08726646259971645
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.26179938779914935
    theta_A_0: 0.38222710774127516
    theta_A_a: 2.2174325057497075
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.7853981633974483
  x_dot:
  - 0.09333153026739188
  - 0.0
  - -0.12253600463291892
  Omega:
  - 0.0
  - -3.2748577438783038
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.08542903332564679
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 1.6027840896478945e-16
    x_dot_mps: 3.7135940707207796e-15
    max_scaled_violation: 3.4972025275692435e-16
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 1.6027840896478945e-16
    - 1.3803492123408542e-08
    - 9.305001290603417e-09
    x_dot_mps:
    - 3.7135940707207796e-15
    - 2.2942704737202322e-07
    - 1.5334881438646992e-07
    Omega_radps:
    - 3.0201292385770585e-14
    - 1.4451172072327267e-06
    - 3.200463898345163e-07
    J:
    - 0.08542903332564679
    - 0.08545896623689911
    - 0.08546582983053422
    J_change: 0.0004307259892215402
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 200
    wall_s: 13.79
    message: Optimization terminated successfully
    continuation_from: hover_abdomen
    steps: 1
    step_mps: 0.05
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - 0.25
  - 0.0
  - 0.0
  displacement_per_period_m:
  - 0.02126295301395758
  - 0.0
  - 0.0
  floquet_multipliers:
    modulus:
    - 7.324099579462466
    - 1.2068500718527033
    - 1.2068500718527033
    - 1.0000000000722309
    - 1.0
    - 0.9999999999997262
    - 0.9999999999992654
    - 0.8864450282462925
    - 0.8864450282462925
    - 0.5928304218370887
    - 0.09987206450991379
    - 0.04057664556484968
    real:
    - 7.324099579462466
    - 0.7868087448671091
    - 0.7868087448671091
    - 1.0000000000722309
    - 1.0
    - 0.9999999999997262
    - 0.9999999999992654
    - 0.8021301614122935
    - 0.8021301614122935
    - 0.5928304218370887
    - 0.09987206450991379
    - 0.04057664556484968
    imag:
    - 0.0
    - 0.9151060566576529
    - -0.9151060566576529
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.37732213326978076
    - -0.37732213326978076
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 7.324099579462466
  power:
    mean_W: 0.004555600067569814
    mean_positive_W: 0.005943435146932818
    mean_positive_W_per_kg: 19.30313461166878
    mean_W_by_joint:
      right_wing: 0.0023124293389628747
      left_wing: 0.0023124293389628747
      abdomen: -6.925861035593476e-05
  active_bounds:
  - theta_m (upper)
  - psi_m (lower)
  - psi_0 (lower)
  - theta_A_m (upper)
  - theta_B (upper)
mean_velocity:
- 0.25
- 0.0
- 0.0
