# The paper's MPC initial state (model.md §8, full precision) on the Table 1 kinematics with
# abdomen undulation: the start of the closed-loop demo (./fwuav demo flies 3 periods with MPC).
# The printed R(0) is only 4-digit; the full-precision matrix below is a rotation to 7e-10 and is projected onto SO(3) explicitly.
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
  x: [-3.13179929e-04, 3.67759570e-04, -3.94406282e-04]
  R:
    # rows of R(0); model.md lists its columns
    matrix:
      - [0.736464669, 0.0163409449, 0.676278615]
      - [-0.0129609847, 0.999865543, -0.0100453278]
      - [-0.676351835, -0.00136720775, 0.736577441]
    project_to_so3: true
  x_dot: [-0.241199633, 0.0100137324, -0.078693592]
  Omega: [-0.0436794784, -2.29068775, -0.0486642396]
simulation:
  # Uncontrolled, this state leaves the envelope at t = 2.37 T (paper_initial_uncontrolled).
  periods: 3
  substeps_per_period: 100
