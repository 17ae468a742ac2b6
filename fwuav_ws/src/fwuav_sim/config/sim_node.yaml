# Parameters of fwuav_sim/sim_node (node name fwuav_sim): every parameter at its default.
# Installed to share/fwuav_sim/config/sim_node.yaml. Copy it, change what you need, and pass it:
#   ros2 run fwuav_sim sim_node --ros-args --params-file sim_node.yaml
#   ./fwuav sim --params-file fwuav_ws/src/fwuav_sim/config/sim_node.yaml
# A -p name:=value (or a ./fwuav option) after the file wins; decimal parameters also take
# whole numbers (20 = 20.0). An unknown name, a wrong type or a value out of range stops the
# node with exit status 2 and a message naming the parameter and what it accepts.
fwuav_sim:
  ros__parameters:
    # scenario YAML file or shipped name: initial state, hover kinematics, model (a string)
    scenario: hover_abdomen
    # the reference hover orbit X_d named on /fwuav/simulator_info; empty: the shipped orbit whose variant and kinematics the scenario flies, if any (a string)
    reference: ""
    # aerodynamic model variant (paper | consistent); empty: the scenario's (a string)
    variant: ""
    # the air's velocity: VX,VY,VZ [m/s, NED] or a wind file (path or shipped name, e.g. wind/gust_head_0.5); empty: the scenario's wind (none: still air); docs/model.md §4.4 (a string)
    wind: ""
    # integrator steps per flapping period (an integer in [1, 100000])
    substeps_per_period: 100
    # flapping periods to fly; 0 = until stopped (an integer in [0, 10000000])
    periods: 0
    # wait at each period boundary for that period's command (true or false)
    lockstep: true
    # free-running pace, flight s per wall s; 0 = as fast as possible (a number in [0, 1000])
    real_time_factor: 1.0
    # lock-step (or wait_first_command): longest wait for a period's command [s] (a number in [0.001, 86400])
    command_timeout_s: 30.0
    # on a command timeout: hold (fly Delta = 0, warn) | stop (a string)
    on_timeout: hold
    # lock-step (or wait_first_command): wait this long at start for a command publisher [s] (a number in [0, 86400])
    wait_for_controller_s: 0.0
    # largest |Delta| accepted in a command [rad] (a number in [0, 1.5])
    delta_bound_rad: 0.5
    # knot intervals per period in a command (docs/model.md §8) (an integer in [1, 1000])
    n_s: 10
    # what a command's sixth Delta acts on: psi_0 (the paper) | psi_m (the authors' code; the MPC's formulation authors); docs/model.md §3.3 (a string)
    sixth_control: psi_0
    # whether the joint motion carries the rates of Delta: with | without (the authors' kinematics; the MPC's delta_rates); empty: the scenario's; docs/model.md §3.3 (a string)
    delta_rates: ""
    # free-running: wait (up to command_timeout_s) for the first period's command, then run free (for mpc_node ahead:=true) (true or false)
    wait_first_command: false
    # before the first period, wait for this many nodes subscribed to the body state or the boundary state (e.g. 1 for a recorder) (an integer in [0, 1000])
    wait_for_subscribers: 0
    # longest wait for those subscribers [s] (a number in [0, 3600])
    startup_timeout_s: 10.0
    # prefix of this vehicle's TF frame names (e.g. uav1/); auto: the node's namespace (/uav1 -> uav1/, none at the root); docs/ros2.md, Frames (a string)
    frame_prefix: auto
    # publish /clock (simulation time); false for all but one simulator of a graph (true or false)
    publish_clock: true
    # the sensors on fwuav/mocap/pose and fwuav/imu: flappy (Flappy's figures) or a sensors YAML file; empty: the scenario's sensors: (none: no sensor topics); docs/sensing.md (a string)
    sensors: ""
    # seed of the sensors' noise; -1: the sensors' own seed: (an integer in [-1, 2147483647])
    sensor_seed: -1
