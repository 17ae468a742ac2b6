# Joint torques, powers and aerodynamic loads at one substep (model.md sections 4-5).
# stamp: simulation time; frame_id: "fwuav_body".
std_msgs/Header header
float64 time_s
uint32 period_index
uint32 substep_index

# Joint torques tau_R, tau_L, tau_A [N m], resolved in B, reconstructed from the second block row
# of the Euler-Lagrange equations (paper Prop. 4).
geometry_msgs/Vector3 torque_right
geometry_msgs/Vector3 torque_left
geometry_msgs/Vector3 torque_abdomen
# Joint powers P_i = tau_i . (Q_i Omega_i) [W].
float64 power_right
float64 power_left
float64 power_abdomen
# Net aerodynamic force F_i [N] and moment M_i about the wing root [N m], resolved in the wing frame i.
geometry_msgs/Vector3 aero_force_right
geometry_msgs/Vector3 aero_force_left
geometry_msgs/Vector3 aero_moment_right
geometry_msgs/Vector3 aero_moment_left
