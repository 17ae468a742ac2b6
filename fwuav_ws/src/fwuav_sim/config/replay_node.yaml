# Parameters of fwuav_sim/replay_node (node name fwuav_replay): every parameter at its default.
# Installed to share/fwuav_sim/config/replay_node.yaml. Copy it, change what you need, and pass it:
#   ros2 run fwuav_sim replay_node --ros-args --params-file replay_node.yaml -p bag:=DIR
#   ./fwuav replay DIR --params-file fwuav_ws/src/fwuav_sim/config/replay_node.yaml
# A -p name:=value (or a ./fwuav option) after the file wins; decimal parameters also take
# whole numbers (20 = 20.0). An unknown name, a wrong type or a value out of range stops the
# node with exit status 2 and a message naming the parameter and what it accepts.
fwuav_replay:
  ros__parameters:
    # bag directory (or .mcap file) to replay (a string)
    bag: ""
    # replay speed, multiple of recorded time; 0 = as fast as possible (a number in [0, 1e+06])
    rate: 1.0
    # topics to replay; empty = all (a list of strings)
    topics: [""]
    # replay the bag this many times (an integer in [1, 1000000])
    loop: 1
    # before the first message, wait until every replayed topic has this many subscribers (1: a recorder started after the replay gets every message); 0 = start at once (an integer in [0, 1000])
    wait_for_subscribers: 0
    # longest wait for those subscribers [s] (a number in [0, 3600])
    startup_timeout_s: 10.0
