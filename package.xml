<?xml version="1.0"?>
<package format="3">
  <name>hybrid_local_planner</name>
  <version>0.1.0</version>
  <description>
    A move_base local-planner plugin that runs DWA and a learned Soft Actor-Critic planner
    (SACPlanner, on a polar image of the local costmap) side by side and lets SAC drive only
    while the path ahead is blocked. Ships its own faithful DWA, a pretrained CPU model, the
    tools to retrain it, and a 2-D simulator that reproduces the paper's experiments.
  </description>
  <maintainer email="maintainers@hybrid-local-planner.invalid">hybrid_local_planner maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>roscpp</depend>
  <depend>rospy</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>tf2_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>pluginlib</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>nav_core</depend>
  <depend>costmap_2d</depend>
  <depend>eigen</depend>
  <depend>tinyxml2</depend>
  <depend>boost</depend>

  <build_depend>message_generation</build_depend>
  <build_depend>pybind11-dev</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-pil</exec_depend>
  <exec_depend>python3-tqdm</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>rosservice</test_depend>
  <test_depend>rosgraph</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>python3-pytest</test_depend>

  <export>
    <nav_core plugin="${prefix}/hybrid_local_planner_plugins.xml" />
    <nav_core plugin="${prefix}/test/ros/test_plugins.xml" />
  </export>
</package>
