<!-- One scenario run through ROS, recorded to a bag: the nav_sim bridge (on simulated time), the
     controller (local_planner_harness named move_base, or the real move_base where installed), the
     planner plugin (dwa: DWAPlannerROS; sac and hybrid: HybridPlannerROS in that mode) and, for sac
     and hybrid, the SACPlanner service. The launch ends when the bridge reports the outcome.
       roslaunch hybrid_local_planner run_scenario.launch scenario:=C4 seed:=2 planner:=hybrid bag:=/tmp/c4.bag
     With lock_step:=true (the default) the simulated clock advances a control period only after the
     controller's command for it arrived, so the run is the in-process run of the same episode with
     the controller-only loop (python -m nav_sim run ... executive controller), step for step. -->
<launch>
  <arg name="scenario" default="C4" doc="C1..C4, a scenario file, or barn:&lt;0..299&gt;"/>
  <arg name="seed" default="0" doc="run seed (odd seeds swap start and goal in C1 and C2)"/>
  <arg name="planner" default="hybrid" doc="dwa, sac or hybrid"/>
  <arg name="controller" default="harness" doc="harness (local_planner_harness) or move_base (the navigation stack must be installed)"/>
  <arg name="bag" default="" doc="bag file to record (empty: no recording)"/>
  <arg name="lock_step" default="true" doc="advance the clock a control period only after its cmd_vel (deterministic)"/>
  <arg name="real_time_factor" default="1.0" doc="simulated seconds per wall second when not locked"/>
  <arg name="time_limit" default="0" doc="simulated seconds after which the run is a timeout (0: the scenario's own)"/>
  <arg name="controller_frequency" default="5.0" doc="control rate (Hz); the simulator's planner rate is 5 Hz"/>
  <arg name="sac_timeout" default="10.0" doc="the hybrid's SAC deadline (s); large so a slow machine never falls back (as in-process)"/>
  <arg name="lock_step_timeout" default="20.0" doc="wall seconds the locked bridge waits for a period's cmd_vel"/>
  <arg name="hybrid_params" default="" doc="sac and hybrid: a YAML file of hybrid-core parameters loaded over config/hybrid.yaml (empty: none)"/>

  <arg name="_plugin" value="$(eval 'DWAPlannerROS' if arg('planner') == 'dwa' else 'HybridPlannerROS')"/>
  <arg name="_record" value="$(eval arg('bag') != '')"/>
  <arg name="_harness" value="$(eval arg('controller') == 'harness')"/>
  <arg name="_extra_hybrid" value="$(eval arg('planner') != 'dwa' and arg('hybrid_params') != '')"/>

  <param name="/use_sim_time" value="true"/>

  <node pkg="hybrid_local_planner" type="nav_sim_bridge" name="nav_sim_bridge" output="screen" required="true">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="time_limit" value="$(arg time_limit)"/>
    <param name="publish_costmap" value="$(arg _harness)"/>
    <param name="lock_step" value="$(arg lock_step)"/>
    <param name="lock_step_timeout" value="$(arg lock_step_timeout)"/>
    <param name="exit_on_outcome" value="true"/>
    <!-- harness: the run starts with the controller's first command (its loop runs); move_base: with the goal the bridge sends. -->
    <param name="start_trigger" value="$(eval 'cmd_vel' if arg('_harness') else 'goal')"/>
    <param name="send_goal" value="$(eval not arg('_harness'))"/>
    <rosparam if="$(arg _record)" param="await_subscribers">[/run_recorder]</rosparam>
    <!-- sac and hybrid: the world starts once the SACPlanner service is offered (its model loads slowly). -->
    <rosparam if="$(eval arg('planner') != 'dwa')" param="await_services">[/sac_planner_service/sac_command]</rosparam>
  </node>

  <include if="$(eval arg('planner') != 'dwa')" file="$(find hybrid_local_planner)/launch/sac_service.launch"/>

  <group if="$(arg _harness)">
    <node pkg="hybrid_local_planner" type="local_planner_harness" name="move_base" output="screen">
      <param name="base_local_planner" value="hybrid_local_planner/$(arg _plugin)"/>
      <param name="controller_frequency" value="$(arg controller_frequency)"/>
      <param name="plan_topic" value="/nav_sim_bridge/plan"/>
      <!-- lock-step: a cycle waits for the costmap and tf of its own time, which the bridge sends just before the clock tick -->
      <param if="$(arg lock_step)" name="input_wait" value="5.0"/>
      <param name="local_costmap/global_frame" value="odom"/>
      <param name="local_costmap/robot_base_frame" value="base_link"/>
      <param name="local_costmap/rolling_window" value="true"/>
      <param name="local_costmap/costmap_topic" value="/nav_sim_bridge/local_costmap"/>
      <param name="local_costmap/footprint" value="[[0.254, 0.215], [-0.254, 0.215], [-0.254, -0.215], [0.254, -0.215]]"/>
      <param name="local_costmap/footprint_padding" value="0.01"/>
      <rosparam file="$(find hybrid_local_planner)/config/dwa_jackal.yaml" command="load" ns="$(arg _plugin)"/>
      <rosparam if="$(eval arg('planner') != 'dwa')" file="$(find hybrid_local_planner)/config/hybrid.yaml" command="load" ns="$(arg _plugin)/hybrid"/>
      <param if="$(eval arg('planner') != 'dwa')" name="$(arg _plugin)/hybrid/mode" value="$(arg planner)"/>
      <param if="$(eval arg('planner') != 'dwa')" name="$(arg _plugin)/hybrid/sac_timeout" value="$(arg sac_timeout)"/>
      <rosparam if="$(arg _extra_hybrid)" file="$(arg hybrid_params)" command="load" ns="$(arg _plugin)/hybrid"/>
    </node>
  </group>

  <group unless="$(arg _harness)">
    <node pkg="move_base" type="move_base" name="move_base" output="screen">
      <rosparam file="$(find hybrid_local_planner)/config/move_base/move_base.yaml" command="load"/>
      <rosparam file="$(find hybrid_local_planner)/config/move_base/costmap_common.yaml" command="load" ns="global_costmap"/>
      <rosparam file="$(find hybrid_local_planner)/config/move_base/costmap_common.yaml" command="load" ns="local_costmap"/>
      <rosparam file="$(find hybrid_local_planner)/config/move_base/global_costmap.yaml" command="load" ns="global_costmap"/>
      <rosparam file="$(find hybrid_local_planner)/config/move_base/local_costmap.yaml" command="load" ns="local_costmap"/>
      <param name="base_local_planner" value="hybrid_local_planner/$(arg _plugin)"/>
      <param name="controller_frequency" value="$(arg controller_frequency)"/>
      <rosparam file="$(find hybrid_local_planner)/config/dwa_jackal.yaml" command="load" ns="$(arg _plugin)"/>
      <rosparam if="$(eval arg('planner') != 'dwa')" file="$(find hybrid_local_planner)/config/hybrid.yaml" command="load" ns="$(arg _plugin)/hybrid"/>
      <param if="$(eval arg('planner') != 'dwa')" name="$(arg _plugin)/hybrid/mode" value="$(arg planner)"/>
      <param if="$(eval arg('planner') != 'dwa')" name="$(arg _plugin)/hybrid/sac_timeout" value="$(arg sac_timeout)"/>
      <rosparam if="$(arg _extra_hybrid)" file="$(arg hybrid_params)" command="load" ns="$(arg _plugin)/hybrid"/>
    </node>
  </group>

  <!-- The bag: what bag_metrics reads (python -m nav_sim.bag_metrics BAG ...; the plan and costmap
       topics of this launch are /nav_sim_bridge/plan and /nav_sim_bridge/local_costmap, or
       move_base's own with controller:=move_base). -->
  <node if="$(arg _record)" pkg="rosbag" type="record" name="run_recorder" output="log"
        args="-O $(arg bag) /odom /cmd_vel /scan /tf /tf_static /map /nav_sim_bridge/plan /nav_sim_bridge/local_costmap
              /nav_sim_bridge/outcome /nav_sim_bridge/result /nav_sim_bridge/start_offset /move_base/state
              /move_base/$(arg _plugin)/mode /move_base/NavfnROS/plan /move_base/local_costmap/costmap /move_base_simple/goal"/>
</launch>
