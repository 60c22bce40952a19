// Entry point of the local_planner_harness node.
#include <cstring>
#include <iostream>

#include <ros/ros.h>
#include <tf2_ros/transform_listener.h>

#include "hybrid_local_planner/ros/local_planner_harness.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "local_planner_harness");  // removes the ROS remapping arguments
  for (int i = 1; i < argc; ++i)
  {
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0)
    {
      std::cout << hybrid_local_planner::LocalPlannerHarness::usage();
      return 0;
    }
  }
  tf2_ros::Buffer buffer(ros::Duration(10.0));
  tf2_ros::TransformListener listener(buffer);
  ros::AsyncSpinner spinner(2);
  spinner.start();
  hybrid_local_planner::LocalPlannerHarness harness(buffer);
  harness.run();
  return 0;
}
