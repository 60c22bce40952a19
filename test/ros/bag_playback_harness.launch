<!-- Included by the bag_playback_*.test files: a bag of test/bags/ (tools/record_test_bags.py) played
     with rosbag play (clock from the bag) into local_planner_harness (named move_base, configured as in
     hybrid_sim_demo.launch) with hybrid_local_planner/HybridPlannerROS and the SACPlanner service. -->
<launch>
  <arg name="bag" doc="bag name under test/bags/ (without .bag)"/>
  <arg name="rate_tolerance" default="0.2" doc="fraction of the controller rate cmd_vel may fall short by"/>
  <!-- Behaviour is judged in ROS time, so the bag may play slower than real time: a quarter of it gives
       the planner and the service four times the wall time per cycle on a loaded test machine. -->
  <arg name="play_rate" default="0.25" doc="rosbag play --rate"/>
  <arg name="sac_timeout" default="0.5" doc="the hybrid's sac_timeout (wall s)"/>
  <param name="/use_sim_time" value="true"/>
  <include file="$(find hybrid_local_planner)/launch/sac_service.launch"/>
  <node pkg="hybrid_local_planner" type="local_planner_harness" name="move_base" output="screen">
    <param name="base_local_planner" value="hybrid_local_planner/HybridPlannerROS"/>
    <param name="controller_frequency" value="5.0"/>
    <param name="plan_topic" value="/nav_sim_bridge/plan"/>
    <param name="local_costmap/global_frame" value="odom"/>
    <param name="local_costmap/robot_base_frame" value="base_link"/>
    <param name="local_costmap/rolling_window" value="true"/>
    <param name="local_costmap/costmap_topic" value="/nav_sim_bridge/local_costmap"/>
    <param name="local_costmap/footprint" value="[[-0.254, -0.215], [-0.254, 0.215], [0.254, 0.215], [0.254, -0.215]]"/>
    <rosparam file="$(find hybrid_local_planner)/config/dwa_jackal.yaml" command="load" ns="HybridPlannerROS"/>
    <rosparam file="$(find hybrid_local_planner)/config/hybrid.yaml" command="load" ns="HybridPlannerROS/hybrid"/>
    <!-- A loaded test machine can delay the answer beyond the 25 ms default: the switching is under test, not the speed
         (at play_rate 0.25 a 0.2 s control period lasts 0.8 s of wall time). -->
    <param name="HybridPlannerROS/hybrid/sac_timeout" value="$(arg sac_timeout)"/>
  </node>
  <test test-name="bag_playback_$(arg bag)" pkg="hybrid_local_planner" type="bag_playback_checker.py" time-limit="900.0">
    <param name="bag" value="$(find hybrid_local_planner)/test/bags/$(arg bag).bag"/>
    <param name="rate_tolerance" value="$(arg rate_tolerance)"/>
    <param name="play_rate" value="$(arg play_rate)"/>
  </test>
</launch>
