# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [0.5, 0.0, 0.0] m/s NED); J = 0.106315
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: -0.25299461746874113
  right:
    phi_m: 0.5836093618166014
    phi_K: 0.8407327903550668
    phi_0: -0.004086269047336327
    theta_m: 0.6981316992885563
    theta_C: 1.337325520490158
    theta_0: 0.12346763966404775
    theta_a: 0.508476549196147
    psi_m: 0.0
    psi_a: 2.7130166861542935
    psi_0: -0.08726646259971647
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.2617993877991494
    theta_A_0: 0.23151730866096695
    theta_A_a: 2.7964680837521976
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.7724488951005695
  x_dot:
  - 0.3713457045987019
  - 0.0
  - -0.21418591781836313
  Omega:
  - 0.0
  - -0.26347695695112744
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.1063150870461389
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 3.9514006937653397e-16
    x_dot_mps: 1.581756167488472e-14
    max_scaled_violation: 1.3988810110276974e-15
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 3.9514006937653397e-16
    - 8.262635982118445e-09
    - 2.9356122671871246e-08
    x_dot_mps:
    - 1.581756167488472e-14
    - 4.225480213037437e-07
    - 7.213538433365887e-07
    Omega_radps:
    - 5.07431375740262e-14
    - 5.502016890812644e-06
    - 5.518891510569723e-06
    J:
    - 0.1063150870461389
    - 0.10634680655872311
    - 0.10634678038403456
    J_change: 0.00029835382226085154
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 202
    wall_s: 20.42
    message: Optimization terminated successfully
    continuation_from: hover_abdomen
    steps: 1
    step_mps: 0.05
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - 0.5
  - 0.0
  - 0.0
  displacement_per_period_m:
  - 0.04252590602791516
  - 0.0
  - 0.0
  floquet_multipliers:
    modulus:
    - 5.248631488667618
    - 1.369568613629346
    - 1.369568613629346
    - 1.0682587195694992
    - 1.000000000001
    - 1.0000000000001328
    - 1.0
    - 0.8006552208958466
    - 0.8006552208958466
    - 0.603188216968769
    - 0.044038775148907215
    - 0.031334138641486306
    real:
    - 5.248631488667618
    - 0.9434951538213548
    - 0.9434951538213548
    - 1.0682587195694992
    - 1.000000000001
    - 1.0000000000001328
    - 1.0
    - 0.7400918004229697
    - 0.7400918004229697
    - 0.603188216968769
    - 0.044038775148907215
    - 0.031334138641486306
    imag:
    - 0.0
    - 0.9927411959590609
    - -0.9927411959590609
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.3054716184761919
    - -0.3054716184761919
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 5.248631488667618
  power:
    mean_W: 0.004518963766282675
    mean_positive_W: 0.005309909382149909
    mean_positive_W_per_kg: 17.245564735790545
    mean_W_by_joint:
      right_wing: 0.002218113018427023
      left_wing: 0.002218113018427023
      abdomen: 8.273772942863009e-05
  active_bounds:
  - theta_m (upper)
  - psi_m (lower)
  - psi_0 (lower)
  - theta_A_m (upper)
mean_velocity:
- 0.5
- 0.0
- 0.0
