# Orbit from ./fwuav orbit (variant paper, abdomen varying, mean velocity [0.0, 0.0, -0.2] m/s NED); J = 0.107702
model:
  variant: paper
kinematics:
  f: 11.757539032132236
  beta: 0.2731409160292056
  right:
    phi_m: 0.717858843534912
    phi_K: 0.9335148143209717
    phi_0: -0.02068806765299146
    theta_m: 0.6981317007977318
    theta_C: 2.8905598709082505
    theta_0: 0.21258076056352615
    theta_a: 0.5183548753034682
    psi_m: 0.0
    psi_a: 2.084685874411696
    psi_0: -0.08726646259971647
    psi_N: 2.0
  abdomen:
    theta_A_m: 0.2617993877991494
    theta_A_0: 0.32707613742292374
    theta_A_a: 2.6678299612870706
initial_state:
  x:
  - 0.0
  - 0.0
  - 0.0
  R:
    theta_B: 0.7853981633974483
  x_dot:
  - -0.2726795478076706
  - 0.0
  - -0.19686729542962117
  Omega:
  - 0.0
  - 0.45358633664889036
  - 0.0
simulation:
  periods: 1
  substeps_per_period: 200
orbit:
  J: 0.1077024461376217
  abdomen: varying
  substeps_per_period: 200
  residuals:
    x_m: 1.7753409578501e-14
    x_dot_mps: 4.683158433833321e-13
    max_scaled_violation: 3.36203287432113e-14
  refinement:
    substeps:
    - 200
    - 400
    - 800
    x_m:
    - 1.7753409578501e-14
    - 4.001269925369999e-07
    - 2.164782858239512e-07
    x_dot_mps:
    - 4.683158433833321e-13
    - 1.4400648399309644e-05
    - 7.75388560007718e-06
    Omega_radps:
    - 5.386251254238709e-13
    - 0.0003577970037677569
    - 0.00020164615601625524
    J:
    - 0.1077024461376217
    - 0.10775218952816937
    - 0.10775274999470077
    J_change: 0.0004670632737050176
    passed: true
  solver:
    method: SLSQP (scipy), batched forward differences
    iterations: 188
    wall_s: 14.04
    message: Optimization terminated successfully
    continuation_from: hover_abdomen
    steps: 1
    step_mps: 0.05
    trust: 0.1
    fixed:
      f: 11.757539032132236
  mean_velocity_mps:
  - 0.0
  - 0.0
  - -0.2
  displacement_per_period_m:
  - 0.0
  - 0.0
  - -0.017010362411166064
  floquet_multipliers:
    modulus:
    - 15.22684115575172
    - 2.522170795278796
    - 1.0045752469956368
    - 1.0045752469956368
    - 1.0000000000001328
    - 1.0
    - 0.9999999999992654
    - 0.7554322959653993
    - 0.6467400424904753
    - 0.15859525054920354
    - 0.08873860308536674
    - 0.010137499453696528
    real:
    - 15.22684115575172
    - 2.522170795278796
    - 0.7745819367336788
    - 0.7745819367336788
    - 1.0000000000001328
    - 1.0
    - 0.9999999999992654
    - 0.7554322959653993
    - 0.6467400424904753
    - 0.15859525054920354
    - 0.08873860308536674
    - 0.010137499453696528
    imag:
    - 0.0
    - 0.0
    - -0.6396829293972506
    - 0.6396829293972506
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    - 0.0
    largest_modulus: 15.22684115575172
  power:
    mean_W: 0.00650182381282592
    mean_positive_W: 0.008713789498490287
    mean_positive_W_per_kg: 28.30071288889343
    mean_W_by_joint:
      right_wing: 0.003220561790013683
      left_wing: 0.0032205617900136823
      abdomen: 6.070023279855378e-05
  active_bounds:
  - theta_m (upper)
  - psi_m (lower)
  - psi_0 (lower)
  - theta_A_m (upper)
  - theta_B (upper)
mean_velocity:
- 0.0
- 0.0
- -0.2
