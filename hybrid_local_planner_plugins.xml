<library path="lib/libhybrid_local_planner">
  <class name="hybrid_local_planner/DWAPlannerROS" type="hybrid_local_planner::DWAPlannerROS"
         base_class_type="nav_core::BaseLocalPlanner">
    <description>
      Dynamic Window Approach local planner that behaves as ROS's dwa_local_planner/DWAPlannerROS
      (same parameters, same decisions), on a ROS-free core.
    </description>
  </class>
  <class name="hybrid_local_planner/HybridPlannerROS" type="hybrid_local_planner::HybridPlannerROS"
         base_class_type="nav_core::BaseLocalPlanner">
    <description>
      The hybrid local planner: DWA and SACPlanner run every cycle; SAC drives while the path
      through the next waypoints is blocked (three blocked verdicts in a row), DWA otherwise.
      DWA parameters as DWAPlannerROS's; the hybrid's own under hybrid/.
    </description>
  </class>
  <class name="hybrid_local_planner/SACPlannerROS" type="hybrid_local_planner::SACPlannerROS"
         base_class_type="nav_core::BaseLocalPlanner">
    <description>
      SACPlanner alone through the SacCommand service, with the hybrid's waypoints and SAC goal
      choice (the hybrid in its forced sac mode).
    </description>
  </class>
</library>
