# The simulator's timing contract (docs/controllers.md), published once at start-up on
# /fwuav/simulator_info, reliable and transient local (keep last 1), so a controller that starts
# later still receives it: everything needed to answer the period boundaries without a scenario file.
# stamp: simulation time of the first period boundary; frame_id: "fwuav_ned".
std_msgs/Header header

# The scenario flown (shipped name or path) and the reference hover orbit X_d its kinematics belong
# to (a shipped orbit name; "" if the simulator was not told).
string scenario
string reference
# Aerodynamic model variant of the plant: "paper" or "consistent".
string variant

# The flapping period T = 1/f [s] and frequency f [Hz]; period p starts at t = p T.
float64 period_s
float64 frequency_hz
# Integrator steps per period: the body state is published at every one, substep 0 at the boundary.
uint32 substeps_per_period
# Knot intervals per period of a command: its knot_times_s must be start_time_s + k T / n_s,
# k = 0 .. n_s (to time_tolerance_s), its delta 6 x (n_s + 1) values, zero at both boundary knots.
uint32 n_s
float64 time_tolerance_s
# The largest |Delta| accepted [rad]; what the sixth Delta acts on: "psi_0" (the paper) or "psi_m".
float64 delta_bound_rad
string sixth_control
# Whether the joint motion carries the rates of Delta: "with" (this project) or "without" (the
# authors' kinematics, docs/model.md §3.3).
string delta_rates

# Lock-step: the simulator waits at every boundary up to command_timeout_s [s] for that period's
# command; free-running: it runs at real_time_factor and flies Delta = 0 in a period whose command
# has not arrived (with wait_first_command it waits for the first period's command only).
bool lockstep
float64 real_time_factor
bool wait_first_command
float64 command_timeout_s
# What a missing command does when the simulator waits: "hold" (fly Delta = 0) or "stop".
string on_timeout
# How long the simulator waits at start for a command publisher [s]; 0: with none it flies open loop.
float64 wait_for_controller_s
