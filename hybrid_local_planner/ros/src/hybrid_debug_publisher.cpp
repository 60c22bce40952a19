#include "hybrid_local_planner/ros/hybrid_debug_publisher.h"

#include <cmath>

#include <geometry_msgs/PointStamped.h>
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Path.h>

namespace hybrid_local_planner
{
namespace
{
geometry_msgs::Twist toTwist(const Velocity2D& velocity)
{
  geometry_msgs::Twist twist;
  twist.linear.x = velocity.vx;
  twist.linear.y = velocity.vy;
  twist.angular.z = velocity.vth;
  return twist;
}

geometry_msgs::PoseStamped poseAt(double x, double y, double yaw, const std_msgs::Header& header)
{
  geometry_msgs::PoseStamped pose;
  pose.header = header;
  pose.pose.position.x = x;
  pose.pose.position.y = y;
  pose.pose.orientation.z = std::sin(yaw / 2.0);
  pose.pose.orientation.w = std::cos(yaw / 2.0);
  return pose;
}
}  // namespace

HybridMode toModeMessage(const hybrid::HybridDecision& decision, const std::string& frame, const ros::Time& stamp)
{
  HybridMode msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = frame;
  msg.mode = hybrid::driverName(decision.driver);
  msg.configured_mode = hybrid::plannerModeName(decision.mode);
  msg.reason = hybrid::modeReasonName(decision.reason);
  msg.message = decision.message;
  msg.cycle = decision.cycle;
  msg.valid = decision.valid;

  msg.blocked_history.assign(decision.filter.history.begin(), decision.filter.history.end());
  msg.blocked_fraction = decision.filter.blocked_fraction;
  msg.filter_blocked = decision.filter.blocked;
  msg.path_blocked = decision.path_blocked;
  msg.clearance_checked = decision.verdict.checked;
  msg.clearance_blocked = decision.verdict.blocked;
  if (decision.verdict.blocked)
  {
    msg.first_blocked_point.x = decision.verdict.first_blocked.x;
    msg.first_blocked_point.y = decision.verdict.first_blocked.y;
    msg.first_blocked_distance = decision.verdict.blocked_distance;
    msg.first_blocked_cost = decision.verdict.blocked_cost;
  }
  msg.waypoint_count = static_cast<uint32_t>(decision.waypoints.points.size());
  msg.waypoint_spacing = decision.waypoints.spacing;
  msg.sac_goal_index = decision.sac_goal.valid ? static_cast<int32_t>(decision.sac_goal.waypoint_index) : -1;
  msg.sac_goal_all_blocked = decision.sac_goal.valid && decision.sac_goal.all_blocked;
  msg.stuck = decision.watchdog.stuck;
  msg.time_without_progress = decision.watchdog.time_without_progress;

  msg.sac_status = hybrid::sacStatusName(decision.sac.status);
  msg.sac_message = decision.sac.message;
  msg.sac_latency = decision.sac.latency_s;
  msg.sac_wait = decision.sac.wait_s;
  msg.sac_inference_time = decision.sac.inference_time_s;
  msg.fallback = decision.fallback;
  msg.fallback_count = decision.fallback_count;
  msg.sac_failure_count = decision.sac_failure_count;

  msg.dwa_command = toTwist(decision.dwa.cmd);
  msg.dwa_valid = decision.dwa.valid;
  msg.dwa_message = decision.dwa.message;
  msg.sac_command = toTwist(decision.sac.raw);
  msg.command = toTwist(decision.command);
  if (decision.sac.status == hybrid::SacStatus::kOk)
  {
    msg.guard_clamped = decision.sac.guard.clamped;
    msg.guard_replaced = decision.sac.guard.replaced;
    msg.guard_reason = decision.sac.guard.reason;
  }
  return msg;
}

HybridDebugPublisher::HybridDebugPublisher(ros::NodeHandle& planner_nh)
  : mode_pub_(planner_nh.advertise<HybridMode>("mode", 10))
  , waypoints_pub_(planner_nh.advertise<nav_msgs::Path>("waypoints", 1))
  , clearance_pub_(planner_nh.advertise<nav_msgs::Path>("clearance_path", 1))
  , blocked_point_pub_(planner_nh.advertise<geometry_msgs::PointStamped>("blocked_point", 1))
  , sac_goal_pub_(planner_nh.advertise<geometry_msgs::PoseStamped>("sac_goal", 1))
{
}

void HybridDebugPublisher::publish(const hybrid::HybridDecision& decision, const std::string& frame,
                                   const ros::Time& stamp)
{
  mode_pub_.publish(toModeMessage(decision, frame, stamp));
  std_msgs::Header header;
  header.stamp = stamp;
  header.frame_id = frame;
  if (waypoints_pub_.getNumSubscribers() > 0)
  {
    nav_msgs::Path path;
    path.header = header;
    for (const auto& waypoint : decision.waypoints.points)
      path.poses.push_back(poseAt(waypoint.x, waypoint.y, waypoint.yaw, header));
    waypoints_pub_.publish(path);
  }
  if (clearance_pub_.getNumSubscribers() > 0)
  {
    nav_msgs::Path path;
    path.header = header;
    const auto& points = decision.verdict.path;
    for (std::size_t i = 0; i < points.size(); ++i)
    {
      const std::size_t next = i + 1 < points.size() ? i + 1 : i;
      const double yaw = next != i ? std::atan2(points[next].y - points[i].y, points[next].x - points[i].x) : 0.0;
      path.poses.push_back(poseAt(points[i].x, points[i].y, yaw, header));
    }
    clearance_pub_.publish(path);
  }
  if (decision.verdict.blocked)
  {
    geometry_msgs::PointStamped point;
    point.header = header;
    point.point.x = decision.verdict.first_blocked.x;
    point.point.y = decision.verdict.first_blocked.y;
    blocked_point_pub_.publish(point);
  }
  if (decision.sac.requested && decision.sac_goal.valid)
  {
    const double yaw = decision.sac_goal.waypoint_index < decision.waypoints.points.size() ?
                           decision.waypoints.points[decision.sac_goal.waypoint_index].yaw :
                           0.0;
    sac_goal_pub_.publish(poseAt(decision.sac_goal.x, decision.sac_goal.y, yaw, header));
  }
}
}  // namespace hybrid_local_planner
