# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [1.0, 0.0, -0.34] m/s NED); J = 0.301394
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: 0.44865866624405093
  right:
    phi_m: 0.6950149389439226
    phi_K: 0.8824153600989466
    phi_0: -0.12214630511248982
    theta_m: 0.6376528866139237
    theta_C: 1.678001041172853
    theta_0: -0.28560369774967764
    theta_a: 0.8038206297166893
    psi_m: 3.60045356984371e-25
    psi_a: 2.6406645288382182
    psi_0: -0.08726645115435319
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.2617993877991494
    theta_A_0: 0.3176302204569748
    theta_A_a: 3.043387440073143
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.2606443632466175
  x_dot:
  - 0.771416585267079
  - 0.0
  - -0.6816089644419596
  Omega:
  - 0.0
  - 4.87854905409745
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.30139399284297125
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 3.2665618956661532e-12
    x_dot_mps: 9.17632722510392e-11
    max_scaled_violation: 9.163247938204223e-12
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 3.2665618956661532e-12
    - 3.695640971067958e-07
    - 2.419607885660343e-07
    x_dot_mps:
    - 9.17632722510392e-11
    - 1.140520432324526e-05
    - 8.274926442209061e-06
    Omega_radps:
    - 1.7819576925148857e-09
    - 0.00021399169798197448
    - 0.00016418244186056086
    J:
    - 0.30139399284297125
    - 0.301396845016689
    - 0.30139803572024393
    J_change: 1.3413927844232764e-05
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 300
    wall_s: 34.94
    message: Iteration limit reached
    continuation_from: fwuav_ws/src/fwuav_sim/scenarios/family/orbit_paper_varying_vx+1.00_vz+0.00.yaml
    steps: 1
    step_mps: 0.05
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - 1.0
  - 0.0
  - -0.34
  displacement_per_period_m:
  - 0.08505181205583032
  - 0.0
  - -0.02891761609898231
  floquet_multipliers:
    modulus:
    - 1.524570024708086
    - 1.4473125282737784
    - 1.4473125282737784
    - 1.0354573422540054
    - 1.0354573422540054
    - 1.000000000001
    - 1.0
    - 0.9999999999992654
    - 0.9983242338748709
    - 0.18634789932634915
    - 0.18634789932634915
    - 0.006913638840766845
    real:
    - 1.524570024708086
    - 0.8409513233999895
    - 0.8409513233999895
    - 0.679932718782029
    - 0.679932718782029
    - 1.000000000001
    - 1.0
    - 0.9999999999992654
    - 0.9983242338748709
    - 0.15141223036875734
    - 0.15141223036875734
    - 0.006913638840766845
    imag:
    - 0.0
    - 1.177928022491206
    - -1.177928022491206
    - 0.7809375170635655
    - -0.7809375170635655
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.10862723451373286
    - -0.10862723451373286
    - 0.0
    largest_modulus: 1.524570024708086
  power:
    mean_W: 0.0073294102186929645
    mean_positive_W: 0.00811252142322387
    mean_positive_W_per_kg: 26.347909786371776
    mean_W_by_joint:
      right_wing: 0.003559839871567889
      left_wing: 0.003559839871567889
      abdomen: 0.0002097304755571865
  active_bounds:
  - psi_m (lower)
  - psi_0 (lower)
  - theta_A_m (upper)
mean_velocity:
- 1.0
- 0.0
- -0.34
