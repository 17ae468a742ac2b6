# State of the body (head + thorax) of the flapping-wing UAV, published every integrator substep.
# Frames: inertial frame I is north-east-down (e3 points down, gravity along +e3);
# body frame B is fixed to the thorax at its mass centre (model.md section 1).

# stamp: simulation time of this state; frame_id: "fwuav_ned" (the inertial frame).
std_msgs/Header header

# Simulation time [s], full float64 precision (the header stamp is rounded to ns).
float64 time_s
# Flapping period this state belongs to (0 for the first), and substep within it
# (0 = period boundary, substeps_per_period - 1 = last substep before the next boundary).
uint32 period_index
uint32 substep_index
uint32 substeps_per_period

# Position x of the body origin [m], resolved in I.
geometry_msgs/Vector3 position
# Attitude R in SO(3), maps B-vectors to I-vectors; column-major: (R00, R10, R20, R01, ..., R22).
float64[9] attitude
# Velocity x_dot of the body origin [m/s], resolved in I.
geometry_msgs/Vector3 velocity
# Angular velocity Omega of the body [rad/s], resolved in B (dR/dt = R hat(Omega)).
geometry_msgs/Vector3 angular_velocity
# Energy E = 1/2 m |x_dot|^2 - m g e3 . x [J], m the total mass (paper eq. for the hover objective).
float64 energy
