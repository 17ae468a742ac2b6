<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>fwuav_mpc</name>
  <version>0.1.0</version>
  <description>Model-predictive controller for the fwuav flapping-wing UAV: re-optimizes the six wing-kinematics parameters Delta every flapping period.</description>
  <maintainer email="fwuav@example.com">fwuav developers</maintainer>
  <license>BSD-3-Clause</license>

  <!-- Every module the code imports, by its rosdep key (tests/test_packaging.py checks it). -->
  <exec_depend>rclpy</exec_depend>
  <exec_depend>ros2launch</exec_depend>
  <exec_depend>fwuav_msgs</exec_depend>
  <exec_depend>fwuav_sim</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-numba</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-pyarrow-pip</exec_depend>
  <exec_depend>python3-gymnasium-pip</exec_depend>
  <exec_depend>python3-sklearn</exec_depend>
  <exec_depend>python3-threadpoolctl-pip</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
