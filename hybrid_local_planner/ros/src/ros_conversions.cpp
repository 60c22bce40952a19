#include "hybrid_local_planner/ros/ros_conversions.h"

#include <cmath>

#include <tf2/LinearMath/Quaternion.h>
#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

namespace hybrid_local_planner
{
namespace
{
geometry_msgs::PoseStamped stampedPose(double x, double y, double yaw, const std::string& frame,
                                       const ros::Time& stamp)
{
  geometry_msgs::PoseStamped p;
  p.header.frame_id = frame;
  p.header.stamp = stamp;
  p.pose.position.x = x;
  p.pose.position.y = y;
  tf2::Quaternion q;
  q.setRPY(0.0, 0.0, yaw);
  p.pose.orientation = tf2::toMsg(q);
  return p;
}
}  // namespace

CostmapView viewOf(const costmap_2d::Costmap2D& costmap)
{
  CostmapView view;
  view.size_x = costmap.getSizeInCellsX();
  view.size_y = costmap.getSizeInCellsY();
  view.resolution = costmap.getResolution();
  view.origin_x = costmap.getOriginX();
  view.origin_y = costmap.getOriginY();
  view.data = costmap.getCharMap();
  return view;
}

Pose2D toPose2D(const geometry_msgs::PoseStamped& pose)
{
  Pose2D out;
  out.x = pose.pose.position.x;
  out.y = pose.pose.position.y;
  out.yaw = tf2::getYaw(pose.pose.orientation);
  return out;
}

Footprint toFootprint(const std::vector<geometry_msgs::Point>& footprint)
{
  Footprint out;
  out.reserve(footprint.size());
  for (const auto& p : footprint)
    out.push_back({ p.x, p.y });
  return out;
}

bool transformPlan(const tf2_ros::Buffer& tf, const std::vector<geometry_msgs::PoseStamped>& plan,
                   const std::string& target_frame, Plan& out, std::string& error)
{
  out.clear();
  if (plan.empty())
  {
    error = "the global plan is empty";
    return false;
  }
  const geometry_msgs::PoseStamped& first = plan.front();
  geometry_msgs::TransformStamped transform;
  try
  {
    transform = tf.lookupTransform(target_frame, ros::Time(), first.header.frame_id, first.header.stamp,
                                   first.header.frame_id, ros::Duration(0.5));
  }
  catch (const tf2::TransformException& ex)
  {
    error = "cannot transform the plan from '" + first.header.frame_id + "' to '" + target_frame + "': " + ex.what();
    return false;
  }
  out.reserve(plan.size());
  for (const auto& pose : plan)
  {
    geometry_msgs::PoseStamped moved;
    tf2::doTransform(pose, moved, transform);
    out.push_back({ moved.pose.position.x, moved.pose.position.y, tf2::getYaw(moved.pose.orientation) });
  }
  return true;
}

nav_msgs::Path toPath(const Plan& plan, const std::string& frame, const ros::Time& stamp)
{
  nav_msgs::Path path;
  path.header.frame_id = frame;
  path.header.stamp = stamp;
  for (const auto& p : plan)
    path.poses.push_back(stampedPose(p.x, p.y, p.yaw, frame, stamp));
  return path;
}

nav_msgs::Path toPath(const std::vector<dwa::Float3>& points, const std::string& frame, const ros::Time& stamp)
{
  nav_msgs::Path path;
  path.header.frame_id = frame;
  path.header.stamp = stamp;
  for (const auto& p : points)
    path.poses.push_back(stampedPose(p[0], p[1], p[2], frame, stamp));
  return path;
}
}  // namespace hybrid_local_planner
