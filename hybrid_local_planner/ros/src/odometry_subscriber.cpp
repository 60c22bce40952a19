#include "hybrid_local_planner/ros/odometry_subscriber.h"

#include <cmath>

namespace hybrid_local_planner
{
OdometrySubscriber::OdometrySubscriber(const std::string& topic)
{
  setTopic(topic);
}

void OdometrySubscriber::setTopic(const std::string& topic)
{
  ros::NodeHandle nh;
  sub_ = nh.subscribe(topic, 1, &OdometrySubscriber::callback, this);
}

void OdometrySubscriber::callback(const nav_msgs::Odometry::ConstPtr& msg)
{
  const auto& t = msg->twist.twist;
  if (!std::isfinite(t.linear.x) || !std::isfinite(t.linear.y) || !std::isfinite(t.angular.z))
  {
    ROS_ERROR_THROTTLE(2.0, "Dropped an odometry message on %s with a non-finite twist (%f, %f, %f)",
                       sub_.getTopic().c_str(), t.linear.x, t.linear.y, t.angular.z);
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  velocity_.vx = t.linear.x;
  velocity_.vy = t.linear.y;
  velocity_.vth = t.angular.z;
  received_ = true;
}

Velocity2D OdometrySubscriber::velocity() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return velocity_;
}

bool OdometrySubscriber::received() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return received_;
}

std::string OdometrySubscriber::topic() const
{
  return sub_.getTopic();
}
}  // namespace hybrid_local_planner
