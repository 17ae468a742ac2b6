"""fwuav_mpc: model-predictive control of the flapping-wing UAV (the core imports no ROS)."""
