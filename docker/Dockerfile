# fwuav on an official ROS 2 Kilted image: builds the workspace and runs the tests.
# Not exercised by CI (no Docker engine runs on the project's machines); kept minimal on purpose.
FROM ros:kilted-ros-base

RUN apt-get update && apt-get install -y --no-install-recommends \
        python3-numpy python3-scipy python3-yaml python3-matplotlib python3-pytest python3-pip \
        ros-kilted-nav-msgs ros-kilted-visualization-msgs ros-kilted-rosgraph-msgs \
    && rm -rf /var/lib/apt/lists/*
RUN pip3 install --break-system-packages numba==0.68.1 mcap==1.6.0 mcap-ros2-support==0.6.0 lz4==4.4.5 rosbags==0.11.9

WORKDIR /fwuav
COPY . /fwuav
RUN . /opt/ros/kilted/setup.sh && cd fwuav_ws && colcon build --symlink-install

ENV ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
CMD ["bash", "-c", ". /opt/ros/kilted/setup.sh && . fwuav_ws/install/setup.sh && python3 -m pytest fwuav_ws/src/*/test tests"]
