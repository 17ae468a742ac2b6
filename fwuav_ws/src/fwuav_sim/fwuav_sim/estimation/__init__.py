"""State estimation from the simulated sensors (docs/sensing.md): the EKF (ekf.py) and the on-board
pipeline that feeds it a flight's measurements (onboard.py). Plain numpy, no ROS."""
