<!-- The recorder alone: ros2 launch fwuav_sim record.launch.xml bag:=DIR [namespace:=/uav1]. It records the
     fwuav topics of its namespace, /clock, /tf and /tf_static (docs/nodes.md, record_node). -->
<launch>
  <arg name="bag" description="bag directory to create (must not exist or be empty)"/>
  <arg name="namespace" default="" description="ROS namespace of the node: it records that namespace's fwuav topics"/>
  <arg name="time_source" default="clock" description="log time: clock (simulation time) | wall"/>
  <node pkg="fwuav_sim" exec="record_node" name="fwuav_recorder" namespace="$(var namespace)" output="screen">
    <param name="output" value="$(var bag)"/>
    <param name="time_source" value="$(var time_source)"/>
  </node>
</launch>
