<library path="lib/libhybrid_local_planner">
  <class name="hybrid_local_planner/DWAPlannerROS" type="hybrid_local_planner::DWAPlannerROS"
         base_class_type="nav_core::BaseLocalPlanner">
    <description>
      Dynamic Window Approach local planner that behaves as ROS's dwa_local_planner/DWAPlannerROS
      (same parameters, same decisions), on a ROS-free core.
    </description>
  </class>
</library>
