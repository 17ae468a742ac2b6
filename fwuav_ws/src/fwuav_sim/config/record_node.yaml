# Parameters of fwuav_sim/record_node (node name fwuav_recorder): every parameter at its default.
# Installed to share/fwuav_sim/config/record_node.yaml. Copy it, change what you need, and pass it:
#   ros2 run fwuav_sim record_node --ros-args --params-file record_node.yaml -p output:=DIR
#   ./fwuav record -o DIR --params-file fwuav_ws/src/fwuav_sim/config/record_node.yaml
# A -p name:=value (or a ./fwuav option) after the file wins; decimal parameters also take
# whole numbers (20 = 20.0). An unknown name, a wrong type or a value out of range stops the
# node with exit status 2 and a message naming the parameter and what it accepts.
fwuav_recorder:
  ros__parameters:
    # bag directory to create (must not exist or be empty) (a string)
    output: ""
    # record every topic whose name starts with one of these; a prefix without a leading / is in the recorder's namespace (fwuav/ under __ns:=/uav1 is /uav1/fwuav/) (a list of strings)
    prefixes: ["fwuav/", "/clock", "/tf", "/tf_static"]
    # log time of each message: clock (simulation time: the last /clock, or a simulator stream's stamp if later) | wall (a string)
    time_source: clock
    # close an MCAP chunk at this uncompressed size [bytes] (an integer in [1024, 1073741824])
    chunk_bytes: 262144
    # close an MCAP chunk at the latest this long after its first message [s] (a number in [0.01, 3600])
    chunk_seconds: 1.0
    # chunk compression: lz4 | none (a string)
    compression: lz4
    # how often to look for new topics [s] (a number in [0.05, 60])
    discovery_period_s: 0.5
