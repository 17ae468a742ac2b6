"""fwuav_sim: flight model and simulator of the flapping-wing UAV (the model imports no ROS)."""
