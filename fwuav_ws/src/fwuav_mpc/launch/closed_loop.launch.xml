<!-- The closed loop: simulator + controller + recorder, as ./fwuav demo flies it.
       ros2 launch fwuav_mpc closed_loop.launch.xml periods:=10 bag:=run1
       ros2 launch fwuav_mpc closed_loop.launch.xml lockstep:=false ahead:=true real_time_factor:=2 bag:=run2
       ros2 launch fwuav_mpc closed_loop.launch.xml namespace:=/uav1 bag:=uav1_bag
     Lock-step (the default) is deterministic: the simulator waits at each boundary for its command. Free-running
     (lockstep:=false) needs the controller ahead (ahead:=true: it answers from predicted boundaries, so a
     command is there when its period starts). docs/ros2.md, "Launch files"; not run on the project's CI
     machines (no ros2 launch there): tests/test_launch_files.py checks it against the nodes. -->
<launch>
  <arg name="namespace" default="" description="ROS namespace of the three nodes (/uav1); topics and TF frames follow it"/>
  <arg name="controller" default="rt-mpc" description="rt-mpc | mpc | learned | open-loop | MODULE:CLASS"/>
  <arg name="scenario" default="hover_abdomen" description="shipped hover scenario: the simulator's start and the controller's reference orbit"/>
  <arg name="periods" default="0" description="flapping periods to fly; 0 = until stopped (Ctrl-C)"/>
  <arg name="lockstep" default="true" description="the simulator waits at each boundary for its command"/>
  <arg name="ahead" default="false" description="the controller answers ahead (set true with lockstep:=false)"/>
  <arg name="real_time_factor" default="1.0" description="free-running pace (lockstep:=false)"/>
  <arg name="wind" default="" description="the plant's wind (VX,VY,VZ [m/s, NED] or a wind file), told to no controller; ./fwuav demo --wind holds a steady one (docs/wind.md)"/>
  <arg name="bag" default="fwuav_bag" description="bag directory the recorder creates (must not exist or be empty)"/>
  <node pkg="fwuav_mpc" exec="controller_node" name="fwuav_controller" namespace="$(var namespace)" output="screen">
    <param name="controller" value="$(var controller)"/>
    <param name="reference" value="$(var scenario)"/>
    <param name="periods" value="$(var periods)"/>
    <param name="ahead" value="$(var ahead)"/>
    <param name="ahead_periods" value="2"/>
  </node>
  <node pkg="fwuav_sim" exec="record_node" name="fwuav_recorder" namespace="$(var namespace)" output="screen">
    <param name="output" value="$(var bag)"/>
  </node>
  <node pkg="fwuav_sim" exec="sim_node" name="fwuav_sim" namespace="$(var namespace)" output="screen">
    <param name="scenario" value="$(var scenario)"/>
    <param name="periods" value="$(var periods)"/>
    <param name="lockstep" value="$(var lockstep)"/>
    <param name="real_time_factor" value="$(var real_time_factor)"/>
    <param name="wait_first_command" value="$(var ahead)"/>
    <param name="wait_for_subscribers" value="2"/>
    <param name="wait_for_controller_s" value="60.0"/>
    <param name="command_timeout_s" value="660.0"/>
    <param name="wind" value="$(var wind)"/>
  </node>
</launch>
