// A local planner plugin for the harness tests: its command reports what it was given, so a
// test can check that the harness passes the plan, the costmap, the pose and the footprint.
#include <cmath>
#include <vector>

#include <costmap_2d/costmap_2d_ros.h>
#include <nav_core/base_local_planner.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <tf2/utils.h>

namespace hybrid_local_planner_test
{
/**
 * @brief Answers linear.x = number of plan poses, linear.y = cost of the robot's cell (-1 off
 *        the map), linear.z = footprint vertex count, angular.z = robot yaw in the costmap frame.
 *
 * Parameters under ~/<name>/, read every cycle: fail (bool): computeVelocityCommands returns
 * false; goal_reached (bool): isGoalReached returns true.
 */
class ProbePlanner : public nav_core::BaseLocalPlanner
{
public:
  void initialize(std::string name, tf2_ros::Buffer* /*tf*/, costmap_2d::Costmap2DROS* costmap_ros) override
  {
    nh_ = ros::NodeHandle("~/" + name);
    costmap_ros_ = costmap_ros;
  }

  bool setPlan(const std::vector<geometry_msgs::PoseStamped>& plan) override
  {
    plan_ = plan;
    return true;
  }

  bool computeVelocityCommands(geometry_msgs::Twist& cmd_vel) override
  {
    bool fail = false;
    nh_.getParam("fail", fail);
    geometry_msgs::PoseStamped pose;
    if (fail || !costmap_ros_->getRobotPose(pose))
      return false;
    const costmap_2d::Costmap2D* grid = costmap_ros_->getCostmap();
    unsigned int mx = 0;
    unsigned int my = 0;
    cmd_vel.linear.x = static_cast<double>(plan_.size());
    cmd_vel.linear.y =
        grid->worldToMap(pose.pose.position.x, pose.pose.position.y, mx, my) ? grid->getCost(mx, my) : -1.0;
    cmd_vel.linear.z = static_cast<double>(costmap_ros_->getRobotFootprint().size());
    cmd_vel.angular.z = tf2::getYaw(pose.pose.orientation);
    return true;
  }

  bool isGoalReached() override
  {
    bool reached = false;
    nh_.getParam("goal_reached", reached);
    return reached;
  }

private:
  ros::NodeHandle nh_;
  costmap_2d::Costmap2DROS* costmap_ros_ = nullptr;
  std::vector<geometry_msgs::PoseStamped> plan_;
};
}  // namespace hybrid_local_planner_test

PLUGINLIB_EXPORT_CLASS(hybrid_local_planner_test::ProbePlanner, nav_core::BaseLocalPlanner)
