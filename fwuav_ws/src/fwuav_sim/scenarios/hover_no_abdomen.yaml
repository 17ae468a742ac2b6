# Hover orbit without abdomen undulation (abdomen fixed at theta_A_0): paper Table 1 (second
# column), full precision (model.md §7). Periodic under the `paper` variant; J = 0.088974.
model:
  variant: paper
kinematics:
  f: 11.397509494702584
  beta: 0.20140832443779796
  right:
    phi_m: 0.665529774654524
    phi_K: 0.013846827369962848
    phi_0: -0.04342468931003591
    theta_m: 0.6980358367530354
    theta_C: 2.996810265698112
    theta_0: 0.3503257591166188
    theta_a: 0.3971369561636204
    psi_m: 0.0003164837436028867
    psi_a: 3.11089934570713
    psi_0: -0.040021442374539154
    psi_N: 2
  abdomen:
    theta_A_m: 0.0
    theta_A_0: 0.7666815861932451
    theta_A_a: 0.0
initial_state:
  x: [0.0, 0.0, 0.0]
  R: {theta_B: 0.5666046498488936}
  x_dot: [-0.24372101561484738, 0.0, -0.08593750610606264]
  Omega: [0.0, -0.17091163427902112, 0.0]
simulation:
  periods: 1
  substeps_per_period: 100
