<!-- The nav_sim simulator as a ROS world: /scan, /odom, tf (odom->base_link, map->odom),
     /map and /clock out, /cmd_vel in. Everything else (move_base, the harness) runs on the
     simulated clock. -->
<launch>
  <arg name="scenario" default="C1" doc="C1..C4, a scenario file, or barn:&lt;0..299&gt;"/>
  <arg name="seed" default="0" doc="run seed (odd seeds swap start and goal in C1 and C2)"/>
  <arg name="real_time_factor" default="1.0" doc="simulated seconds per wall second (0: as fast as possible)"/>
  <arg name="publish_costmap" default="false" doc="publish ~local_costmap with raw costmap_2d values"/>
  <arg name="time_limit" default="3600.0" doc="seconds after which the run ends as a timeout"/>
  <arg name="start_trigger" default="goal" doc="goal: the scenario clock starts with the first goal on goal_topic or ~start; node: with the node"/>
  <arg name="goal_topic" default="/move_base/goal" doc="topic whose first message starts the scenario clock"/>

  <param name="/use_sim_time" value="true"/>

  <node pkg="hybrid_local_planner" type="nav_sim_bridge" name="nav_sim_bridge" output="screen" required="true">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="publish_costmap" value="$(arg publish_costmap)"/>
    <param name="time_limit" value="$(arg time_limit)"/>
    <param name="start_trigger" value="$(arg start_trigger)"/>
    <param name="goal_topic" value="$(arg goal_topic)"/>
  </node>
</launch>
