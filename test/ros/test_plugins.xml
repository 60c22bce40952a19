<library path="lib/libhybrid_local_planner_test_plugins">
  <class name="hybrid_local_planner_test/ProbePlanner" type="hybrid_local_planner_test::ProbePlanner"
         base_class_type="nav_core::BaseLocalPlanner">
    <description>Test-only planner whose command reports what the harness gave it.</description>
  </class>
</library>
