# rosdep keys of the Python packages fwuav imports that have no key in rosdistro (checked
# against ros/rosdistro rosdep/python.yaml: no mcap, mcap-ros2-support or rosbags entry; Dask's
# distributed and pyarrow, for the campaign engine, gymnasium, for the environment, and threadpoolctl, for the
# training, are given the same way; scikit-learn has rosdistro's python3-sklearn). Their
# versions are pinned in requirements.txt. To let `rosdep install` resolve them:
#   echo "yaml file://$PWD/fwuav_ws/rosdep.yaml" | sudo tee /etc/ros/rosdep/sources.list.d/50-fwuav.list
#   rosdep update
# (or skip them: rosdep install ... --skip-keys "python3-mcap-pip python3-mcap-ros2-support-pip
#  python3-rosbags-pip python3-distributed-pip python3-pyarrow-pip python3-gymnasium-pip
#  python3-threadpoolctl-pip", then pip install mcap mcap-ros2-support rosbags distributed pyarrow
#  gymnasium threadpoolctl).
python3-mcap-pip:
  debian:
    pip:
      packages: [mcap]
  ubuntu:
    pip:
      packages: [mcap]
python3-mcap-ros2-support-pip:
  debian:
    pip:
      packages: [mcap-ros2-support]
  ubuntu:
    pip:
      packages: [mcap-ros2-support]
python3-rosbags-pip:
  debian:
    pip:
      packages: [rosbags]
  ubuntu:
    pip:
      packages: [rosbags]
python3-distributed-pip:
  debian:
    pip:
      packages: [distributed]
  ubuntu:
    pip:
      packages: [distributed]
python3-pyarrow-pip:
  debian:
    pip:
      packages: [pyarrow]
  ubuntu:
    pip:
      packages: [pyarrow]
python3-gymnasium-pip:
  debian:
    pip:
      packages: [gymnasium]
  ubuntu:
    pip:
      packages: [gymnasium]
python3-threadpoolctl-pip:
  debian:
    pip:
      packages: [threadpoolctl]
  ubuntu:
    pip:
      packages: [threadpoolctl]
