<!-- The closed loop on estimated state: the simulator with its sensors, the estimator node, the controller
     remapped onto the estimate, and the recorder, as the demo flies it with sensing noisy (lock-step).
       ros2 launch fwuav_mpc closed_loop_sensing.launch.xml periods:=10 bag:=run1
       ros2 launch fwuav_mpc closed_loop_sensing.launch.xml sensors:=my_sensors.yaml sensor_seed:=3 bag:=run2
     docs/sensing.md; not run on the project's CI machines (no ros2 launch there): tests/test_launch_files.py
     checks it against the nodes. -->
<launch>
  <arg name="namespace" default="" description="ROS namespace of the four nodes (/uav1); topics and TF frames follow it"/>
  <arg name="controller" default="rt-mpc" description="rt-mpc | mpc | learned | open-loop | MODULE:CLASS"/>
  <arg name="scenario" default="hover_abdomen" description="shipped hover scenario: the simulator's start and the controller's reference orbit"/>
  <arg name="periods" default="0" description="flapping periods to fly; 0 = until stopped (Ctrl-C)"/>
  <arg name="sensors" default="flappy" description="the sensors: flappy (Flappy's figures) or a sensors YAML file; the estimator assumes the same"/>
  <arg name="sensor_seed" default="0" description="seed of the sensors' noise (and of the estimator's initial fix)"/>
  <arg name="bag" default="fwuav_bag" description="bag directory the recorder creates (must not exist or be empty)"/>
  <node pkg="fwuav_mpc" exec="controller_node" name="fwuav_controller" namespace="$(var namespace)" output="screen">
    <param name="controller" value="$(var controller)"/>
    <param name="reference" value="$(var scenario)"/>
    <param name="periods" value="$(var periods)"/>
    <remap from="fwuav/boundary_state" to="fwuav/estimate/boundary_state"/>
  </node>
  <node pkg="fwuav_sim" exec="estimator_node" name="fwuav_estimator" namespace="$(var namespace)" output="screen">
    <param name="sensors" value="$(var sensors)"/>
    <param name="seed" value="$(var sensor_seed)"/>
    <param name="periods" value="$(var periods)"/>
    <param name="wait_for_subscribers" value="2"/>
  </node>
  <node pkg="fwuav_sim" exec="record_node" name="fwuav_recorder" namespace="$(var namespace)" output="screen">
    <param name="output" value="$(var bag)"/>
  </node>
  <node pkg="fwuav_sim" exec="sim_node" name="fwuav_sim" namespace="$(var namespace)" output="screen">
    <param name="scenario" value="$(var scenario)"/>
    <param name="periods" value="$(var periods)"/>
    <param name="sensors" value="$(var sensors)"/>
    <param name="sensor_seed" value="$(var sensor_seed)"/>
    <param name="wait_for_subscribers" value="2"/>
    <param name="wait_for_controller_s" value="60.0"/>
    <param name="command_timeout_s" value="660.0"/>
  </node>
</launch>
