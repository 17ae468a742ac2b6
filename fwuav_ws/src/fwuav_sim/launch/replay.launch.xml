<!-- Replay a bag: ros2 launch fwuav_sim replay.launch.xml bag:=DIR [rate:=2] [loop:=3]. -->
<launch>
  <arg name="bag" description="bag directory (or .mcap file) to replay"/>
  <arg name="rate" default="1.0" description="replay speed, a multiple of recorded time; 0 = as fast as possible"/>
  <arg name="loop" default="1" description="replay the bag this many times"/>
  <arg name="wait_for_subscribers" default="0" description="wait until every replayed topic has this many subscribers"/>
  <node pkg="fwuav_sim" exec="replay_node" name="fwuav_replay" output="screen">
    <param name="bag" value="$(var bag)"/>
    <param name="rate" value="$(var rate)"/>
    <param name="loop" value="$(var loop)"/>
    <param name="wait_for_subscribers" value="$(var wait_for_subscribers)"/>
  </node>
</launch>
