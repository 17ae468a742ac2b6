# Wing-kinematics command for one flapping period (model.md section 8).
# The six control parameters Delta = (dphi_ms, dtheta_0s, dphi_mk, dphi_0s, dtheta_0k, dpsi_0k) [rad]
# modify the hover kinematics; Delta(t) is piecewise linear between the knots and zero at both
# period boundaries.
# stamp: time the command was computed (simulation time); frame_id: "fwuav_body".
std_msgs/Header header

uint8 N_PARAMS=6
# Index of each parameter in the first dimension of delta.
uint8 PHI_MS=0
uint8 THETA_0S=1
uint8 PHI_MK=2
uint8 PHI_0S=3
uint8 THETA_0K=4
uint8 PSI_0K=5

# Period this command applies to, and its start time [s] (simulation time of the period boundary).
uint32 period_index
float64 start_time_s
# Knot times [s], absolute simulation time, N_s + 1 values from start_time_s to start_time_s + T.
float64[] knot_times_s
# Delta values at the knots [rad], row-major 6 x (N_s + 1): delta[p * (N_s + 1) + k] is parameter p at knot k.
float64[] delta
# Cost J of the whole prediction horizon for the solution this command is the first period of [-].
float64 horizon_cost
# The orbit this period flies and tracks (a path's period, docs/maneuvers.md): a shipped orbit name or an
# orbit file the simulator can read; its kinematics are the base the Delta modify, and its X_d, with its
# period starting at reference_origin [m, NED], is what the tracking error measures against. Empty: the
# simulator's own scenario kinematics and reference orbit (hover, as before paths).
string reference
geometry_msgs/Point reference_origin
