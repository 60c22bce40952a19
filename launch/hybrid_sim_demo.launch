<!-- The hybrid planner driving the nav_sim simulator without move_base: the simulator bridge,
     the SACPlanner service, and local_planner_harness (named move_base, so topics read as
     move_base's) loading the planner plugin and following the simulator's global plan.
       roslaunch hybrid_local_planner hybrid_sim_demo.launch scenario:=C2 rviz:=true -->
<launch>
  <arg name="scenario" default="C2" doc="C1..C4, a scenario file, or barn:&lt;0..299&gt;"/>
  <arg name="seed" default="0" doc="run seed (odd seeds swap start and goal in C1 and C2)"/>
  <arg name="planner" default="HybridPlannerROS" doc="HybridPlannerROS, SACPlannerROS or DWAPlannerROS"/>
  <arg name="mode" default="hybrid" doc="HybridPlannerROS's mode: hybrid, dwa or sac"/>
  <arg name="real_time_factor" default="1.0" doc="simulated seconds per wall second"/>
  <arg name="time_limit" default="90.0" doc="simulated seconds after which the run ends as a timeout"/>
  <arg name="controller_frequency" default="5.0" doc="control rate (Hz); the simulator's planner rate is 5 Hz"/>
  <arg name="sac_service" default="true" doc="start the SACPlanner service"/>
  <arg name="rviz" default="false" doc="start RViz with rviz/hybrid.rviz"/>

  <include file="$(find hybrid_local_planner)/launch/nav_sim_bridge.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="publish_costmap" value="true"/>
    <arg name="time_limit" value="$(arg time_limit)"/>
    <!-- The harness takes the bridge's plan and sends no goal: the scenario clock starts with the node. -->
    <arg name="start_trigger" value="node"/>
  </include>
  <include if="$(arg sac_service)" file="$(find hybrid_local_planner)/launch/sac_service.launch"/>

  <node pkg="hybrid_local_planner" type="local_planner_harness" name="move_base" output="screen">
    <param name="base_local_planner" value="hybrid_local_planner/$(arg planner)"/>
    <param name="controller_frequency" value="$(arg controller_frequency)"/>
    <param name="plan_topic" value="/nav_sim_bridge/plan"/>
    <param name="local_costmap/global_frame" value="odom"/>
    <param name="local_costmap/robot_base_frame" value="base_link"/>
    <param name="local_costmap/rolling_window" value="true"/>
    <param name="local_costmap/costmap_topic" value="/nav_sim_bridge/local_costmap"/>
    <param name="local_costmap/footprint" value="[[0.254, 0.215], [-0.254, 0.215], [-0.254, -0.215], [0.254, -0.215]]"/>
    <rosparam file="$(find hybrid_local_planner)/config/dwa_jackal.yaml" command="load" ns="$(arg planner)"/>
    <rosparam file="$(find hybrid_local_planner)/config/hybrid.yaml" command="load" ns="$(arg planner)/hybrid"/>
    <param if="$(eval arg('planner') == 'HybridPlannerROS')" name="$(arg planner)/hybrid/mode" value="$(arg mode)"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find hybrid_local_planner)/rviz/hybrid.rviz"/>
</launch>
