<!-- The simulator alone: ros2 launch fwuav_sim sim.launch.xml [periods:=10] [lockstep:=false real_time_factor:=2]
     [namespace:=/uav1]. Every parameter: docs/nodes.md; this file: docs/ros2.md, "Launch files" (not run on the
     project's CI machines, which have no ros2 launch: tests/test_launch_files.py checks it against the nodes). -->
<launch>
  <arg name="namespace" default="" description="ROS namespace of the node (/uav1); its topics and TF frames follow it"/>
  <arg name="scenario" default="hover_abdomen" description="scenario file or shipped name"/>
  <arg name="periods" default="0" description="flapping periods to fly; 0 = until stopped"/>
  <arg name="lockstep" default="true" description="wait at each period boundary for that period's command"/>
  <arg name="real_time_factor" default="1.0" description="free-running (lockstep:=false) pace; 0 = as fast as possible"/>
  <arg name="wait_for_subscribers" default="0" description="hold the first sample until this many subscribers"/>
  <arg name="publish_clock" default="true" description="publish /clock; false for all simulators of a graph but one"/>
  <arg name="wind" default="" description="the air's velocity: VX,VY,VZ [m/s, NED] or a wind file; empty: the scenario's (docs/wind.md)"/>
  <node pkg="fwuav_sim" exec="sim_node" name="fwuav_sim" namespace="$(var namespace)" output="screen">
    <param name="scenario" value="$(var scenario)"/>
    <param name="periods" value="$(var periods)"/>
    <param name="lockstep" value="$(var lockstep)"/>
    <param name="real_time_factor" value="$(var real_time_factor)"/>
    <param name="wait_for_subscribers" value="$(var wait_for_subscribers)"/>
    <param name="publish_clock" value="$(var publish_clock)"/>
    <param name="wind" value="$(var wind)"/>
  </node>
</launch>
