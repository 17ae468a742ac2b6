"""The controller on ROS 2: the MPC node (the only module of fwuav_mpc that imports rclpy), the demo
that runs recorder + MPC + simulator as processes over loopback DDS, and the free-running bench."""
