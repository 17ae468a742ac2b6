# Prescribed wing and abdomen angles at one substep (model.md section 3), in radians.
# stamp: simulation time; frame_id: "fwuav_body".
std_msgs/Header header
float64 time_s
uint32 period_index
uint32 substep_index

# Right wing: flapping phi, pitch theta, deviation psi [rad]
# (Q_R = exp(beta e2^) exp(phi_R e1^) exp(-psi_R e3^) exp(theta_R e2^)).
float64 phi_r
float64 theta_r
float64 psi_r
# Left wing [rad] (Q_L = exp(beta e2^) exp(-phi_L e1^) exp(psi_L e3^) exp(theta_L e2^)).
float64 phi_l
float64 theta_l
float64 psi_l
# Abdomen pitch theta_A relative to the body [rad] (Q_A = exp(theta_A e2^)).
float64 theta_a
