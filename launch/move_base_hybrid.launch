<!-- The real move_base with the hybrid local planner and the SACPlanner service, configured for
     a Jackal-like robot (config/move_base_jackal.yaml, config/dwa_jackal.yaml, config/hybrid.yaml).
     Needs the navigation stack (move_base, navfn, costmap_2d). With sim:=true the nav_sim
     simulator provides /map, /scan, /odom, tf and /clock. -->
<launch>
  <arg name="planner" default="HybridPlannerROS" doc="local planner: HybridPlannerROS, SACPlannerROS or DWAPlannerROS"/>
  <arg name="mode" default="hybrid" doc="HybridPlannerROS's mode: hybrid, dwa or sac (forced)"/>
  <arg name="sac_service" default="true" doc="start the SACPlanner service (the hybrid falls back to DWA without it)"/>
  <arg name="sim" default="false" doc="run the nav_sim simulator as the robot"/>
  <arg name="scenario" default="C2" doc="simulator scenario (with sim:=true)"/>
  <arg name="seed" default="0" doc="simulator seed (with sim:=true)"/>
  <arg name="real_time_factor" default="1.0" doc="simulated seconds per wall second (with sim:=true)"/>
  <arg name="time_limit" default="3600.0" doc="simulated seconds after which the run ends as a timeout (with sim:=true)"/>
  <arg name="rviz" default="false" doc="start RViz with rviz/hybrid.rviz"/>

  <include if="$(arg sim)" file="$(find hybrid_local_planner)/launch/nav_sim_bridge.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="time_limit" value="$(arg time_limit)"/>
  </include>
  <include if="$(arg sac_service)" file="$(find hybrid_local_planner)/launch/sac_service.launch"/>

  <node pkg="move_base" type="move_base" name="move_base" output="screen">
    <param name="base_local_planner" value="hybrid_local_planner/$(arg planner)"/>
    <rosparam file="$(find hybrid_local_planner)/config/move_base_jackal.yaml" command="load"/>
    <rosparam file="$(find hybrid_local_planner)/config/dwa_jackal.yaml" command="load" ns="$(arg planner)"/>
    <rosparam file="$(find hybrid_local_planner)/config/hybrid.yaml" command="load" ns="$(arg planner)/hybrid"/>
    <param if="$(eval arg('planner') == 'HybridPlannerROS')" name="$(arg planner)/hybrid/mode" value="$(arg mode)"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find hybrid_local_planner)/rviz/hybrid.rviz"/>
</launch>
