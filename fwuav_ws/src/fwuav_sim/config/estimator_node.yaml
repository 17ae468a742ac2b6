# Parameters of fwuav_sim/estimator_node (node name fwuav_estimator): every parameter at its default.
# Installed to share/fwuav_sim/config/estimator_node.yaml. Copy it, change what you need, and pass it:
#   ros2 run fwuav_sim estimator_node --ros-args --params-file estimator_node.yaml
#   ./fwuav exec -- python -m fwuav_sim.ros.estimator_node --ros-args --params-file fwuav_ws/src/fwuav_sim/config/estimator_node.yaml
# A -p name:=value after the file wins; decimal parameters also take whole numbers (20 = 20.0). An
# unknown name, a wrong type or a value out of range stops the node with exit status 2 and a message
# naming the parameter and what it accepts.
fwuav_estimator:
  ros__parameters:
    # the sensors' data sheet the estimator assumes: flappy (Flappy's figures) or a sensors YAML file (docs/sensing.md) (a string)
    sensors: flappy
    # seed of the initial fix's draw (onboard.initial_fix; the simulator's sensor_seed in-process) (an integer in [0, 2147483647])
    seed: 0
    # publish the estimates of boundaries 0 .. periods, then exit; 0: until stopped (an integer in [0, 100000])
    periods: 0
    # longest wait for the contract, a command or a period's measurements [s] (a number in [0.1, 86400])
    wait_timeout_s: 600.0
    # before the first estimate, wait for this many nodes subscribed to it (a controller remapped onto it, a recorder): a volatile topic's first message is lost to a reader not yet matched (an integer in [0, 1000])
    wait_for_subscribers: 1
    # longest wait for those subscribers [s]; then it starts anyway, with a warning (a number in [0, 3600])
    startup_timeout_s: 10.0
    # prefix of this vehicle's TF frame names (e.g. uav1/); auto: the node's namespace (a string)
    frame_prefix: auto
