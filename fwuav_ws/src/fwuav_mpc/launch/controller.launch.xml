<!-- A controller alone: ros2 launch fwuav_mpc controller.launch.xml [controller:=learned] [namespace:=/uav1].
     It answers the simulator of its namespace (docs/controllers.md). -->
<launch>
  <arg name="namespace" default="" description="ROS namespace of the node (the simulator's)"/>
  <arg name="controller" default="rt-mpc" description="rt-mpc | mpc | learned | open-loop | MODULE:CLASS"/>
  <arg name="reference" default="hover_abdomen" description="hover-orbit scenario: reference X_d and hover kinematics"/>
  <arg name="periods" default="0" description="answer periods 0 .. periods-1, then exit; 0 = until stopped"/>
  <arg name="ahead" default="false" description="answer ahead, from predicted boundaries (a free-running simulator)"/>
  <arg name="ahead_periods" default="2" description="with ahead: this many periods ahead"/>
  <node pkg="fwuav_mpc" exec="controller_node" name="fwuav_controller" namespace="$(var namespace)" output="screen">
    <param name="controller" value="$(var controller)"/>
    <param name="reference" value="$(var reference)"/>
    <param name="periods" value="$(var periods)"/>
    <param name="ahead" value="$(var ahead)"/>
    <param name="ahead_periods" value="$(var ahead_periods)"/>
  </node>
</launch>
