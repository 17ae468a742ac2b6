# fwuav on the official ROS 2 Kilted image (Ubuntu 24.04, Python 3.12): the system's ROS 2, no venv,
# no PyPI wheels. ./fwuav sees the sourced installation (ROS_DISTRO set, rclpy importable) and builds
# with its colcon; the image's command flies the closed loop with ros2 launch (the tests: see README.md).
# Not exercised by CI (see README.md).
FROM ros:kilted-ros-base

WORKDIR /fwuav
COPY . /fwuav

# The packages' dependencies by their rosdep keys (package.xml); the keys rosdistro lacks (mcap,
# mcap-ros2-support, rosbags) come from fwuav_ws/rosdep.yaml and install with pip.
RUN echo "yaml file:///fwuav/fwuav_ws/rosdep.yaml" > /etc/ros/rosdep/sources.list.d/50-fwuav.list \
    && apt-get update \
    && apt-get install -y --no-install-recommends python3-pip python3-colcon-common-extensions \
    && rosdep update --rosdistro "$ROS_DISTRO" \
    && PIP_BREAK_SYSTEM_PACKAGES=1 rosdep install --rosdistro "$ROS_DISTRO" --from-paths fwuav_ws/src --ignore-src -y \
    && rm -rf /var/lib/apt/lists/*
# The versions the project is tested with (requirements.txt): Ubuntu's python3-numba is older.
RUN pip3 install --break-system-packages numba==0.68.1 mcap==1.6.0 mcap-ros2-support==0.6.0 lz4==4.4.5 \
        rosbags==0.11.9

ENV ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
RUN bash -c '. /opt/ros/"$ROS_DISTRO"/setup.bash && ./fwuav build'
# simulator + real-time MPC + recorder, 10 periods lock-step, the bag in /fwuav/runs/launch (docs/ros2.md)
CMD ["bash", "-c", ". /opt/ros/\"$ROS_DISTRO\"/setup.bash && . fwuav_ws/install/setup.bash && ros2 launch fwuav_mpc closed_loop.launch.xml periods:=10 bag:=/fwuav/runs/launch"]
