# Hover orbit with abdomen undulation: paper Table 1 (first column), full precision (model.md §7).
# Periodic under the `paper` aerodynamic variant; J = 0.078708.
model:
  variant: paper
kinematics:
  f: 11.757539032132236        # Hz
  beta: -0.008717319725232837  # rad
  right:
    phi_m: 0.7271302269335149
    phi_K: 0.9492606745002763
    phi_0: -0.19769494686673605
    theta_m: 0.6981317007977318
    theta_C: 2.8288679424545933
    theta_0: 0.4842867057694394
    theta_a: 0.29047197787966106
    psi_m: 0.00044545124666297534
    psi_a: 2.712990327298159
    psi_0: -0.02226250167398165
    psi_N: 2
  abdomen:
    theta_A_m: 0.261790887151756
    theta_A_0: 0.2949976398705914
    theta_A_a: 2.774317325381896
initial_state:
  x: [0.0, 0.0, 0.0]
  R: {theta_B: 0.7313743590334731}
  x_dot: [-0.23318615085675345, 0.0, -0.07640476924165396]
  Omega: [0.0, -2.2582600587168606, 0.0]
simulation:
  periods: 1
  substeps_per_period: 100
