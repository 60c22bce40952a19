#include "hybrid_local_planner/ros/local_planner_inputs.h"

#include <nav_msgs/Path.h>

#include "hybrid_local_planner/ros/ros_conversions.h"

namespace hybrid_local_planner
{
LocalPlannerInputs::LocalPlannerInputs(tf2_ros::Buffer* tf, costmap_2d::Costmap2DROS* costmap_ros,
                                       const std::string& odom_topic)
  : tf_(tf), costmap_ros_(costmap_ros), odometry_(new OdometrySubscriber(odom_topic))
{
}

Plan LocalPlannerInputs::setPlan(const std::vector<geometry_msgs::PoseStamped>& plan, std::string& error)
{
  plan_ = plan;
  Plan transformed;
  if (!transformPlan(*tf_, plan_, costmap_ros_->getGlobalFrameID(), transformed, error))
    transformed.clear();
  return transformed;
}

std::string LocalPlannerInputs::read(CycleInputs& inputs) const
{
  geometry_msgs::PoseStamped robot;
  if (!costmap_ros_->getRobotPose(robot))
    return "could not get the robot pose from the local costmap";
  inputs.pose = toPose2D(robot);
  std::string error;
  if (!transformPlan(*tf_, plan_, costmap_ros_->getGlobalFrameID(), inputs.plan, error))
    return error;
  inputs.costmap = viewOf(*costmap_ros_->getCostmap());
  inputs.footprint = toFootprint(costmap_ros_->getRobotFootprint());
  inputs.velocity = odometry_->velocity();
  inputs.odometry_received = odometry_->received();
  return "";
}

std::string LocalPlannerInputs::globalFrame() const
{
  return costmap_ros_->getGlobalFrameID();
}

PlanPublisher::PlanPublisher(ros::NodeHandle& planner_nh)
  : global_plan_pub_(planner_nh.advertise<nav_msgs::Path>("global_plan", 1))
  , local_plan_pub_(planner_nh.advertise<nav_msgs::Path>("local_plan", 1))
{
}

void PlanPublisher::publish(const Plan& global, const std::vector<dwa::Float3>& local, const std::string& frame)
{
  const ros::Time now = ros::Time::now();
  global_plan_pub_.publish(toPath(global, frame, now));
  local_plan_pub_.publish(toPath(local, frame, now));
}
}  // namespace hybrid_local_planner
