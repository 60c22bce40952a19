<!-- move_base (where the ROS navigation stack is installed) on the nav_sim bridge's world:
     navfn, costmap_2d and the given local planner, configured as nav_sim's scenarios
     (config/move_base/). Start the bridge separately (nav_sim_bridge.launch); its scenario
     clock starts with the goal sent to move_base. HybridPlannerROS also needs the SACPlanner
     service (sac_service.launch). -->
<launch>
  <arg name="base_local_planner" default="hybrid_local_planner/DWAPlannerROS" doc="the local planner plugin"/>
  <arg name="planner_params" default="$(find hybrid_local_planner)/config/dwa_jackal.yaml"
       doc="the plugin's parameters, loaded under ~&lt;plugin name&gt;/ (DWAPlannerROS/, HybridPlannerROS/: its hybrid ones under hybrid/)"/>
  <arg name="_plugin_name" value="$(eval arg('base_local_planner').split('/')[-1])"/>
  <arg name="controller_frequency" default="5.0" doc="control rate (Hz)"/>

  <param name="/use_sim_time" value="true"/>
  <node pkg="move_base" type="move_base" name="move_base" output="screen">
    <rosparam file="$(find hybrid_local_planner)/config/move_base/move_base.yaml" command="load"/>
    <rosparam file="$(find hybrid_local_planner)/config/move_base/costmap_common.yaml" command="load" ns="global_costmap"/>
    <rosparam file="$(find hybrid_local_planner)/config/move_base/costmap_common.yaml" command="load" ns="local_costmap"/>
    <rosparam file="$(find hybrid_local_planner)/config/move_base/global_costmap.yaml" command="load" ns="global_costmap"/>
    <rosparam file="$(find hybrid_local_planner)/config/move_base/local_costmap.yaml" command="load" ns="local_costmap"/>
    <param name="base_local_planner" value="$(arg base_local_planner)"/>
    <param name="controller_frequency" value="$(arg controller_frequency)"/>
    <rosparam file="$(arg planner_params)" command="load" ns="$(arg _plugin_name)"/>
  </node>
</launch>
