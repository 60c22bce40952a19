// HybridPlannerROS driven directly (no harness) on the bundled Costmap2DROS: the inputs the
// harness never passes on (an empty plan, no robot pose because tf refused a NaN pose) must give
// a zero command, false, and a ~mode message naming the reason; a good cycle afterwards works.
#include <cmath>
#include <limits>
#include <mutex>
#include <string>
#include <vector>

#include <costmap_2d/costmap_2d_ros.h>
#include <geometry_msgs/TransformStamped.h>
#include <gtest/gtest.h>
#include <hybrid_local_planner/HybridMode.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "hybrid_local_planner/ros/hybrid_planner_ros.h"

namespace hybrid_local_planner
{
namespace
{
class ModeListener
{
public:
  ModeListener() : sub_(ros::NodeHandle("~").subscribe("HybridPlannerROS/mode", 10,
                                                      &ModeListener::callback, this))
  {
  }

  std::size_t received()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return received_;
  }

  /** The newest message once more than `count` have arrived, waiting at most `seconds`. */
  bool waitMoreThan(std::size_t count, HybridMode& out, double seconds = 3.0)
  {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
    while (ros::WallTime::now() < end)
    {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (received_ > count)
        {
          out = last_;
          return true;
        }
      }
      ros::WallDuration(0.01).sleep();
    }
    return false;
  }

private:
  void callback(const HybridMode& msg)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    last_ = msg;
    ++received_;
  }

  ros::Subscriber sub_;
  std::mutex mutex_;
  HybridMode last_;
  std::size_t received_ = 0;
};

geometry_msgs::TransformStamped robotAt(double x, double y)
{
  geometry_msgs::TransformStamped t;
  t.header.stamp = ros::Time::now();
  t.header.frame_id = "odom";
  t.child_frame_id = "base_link";
  t.transform.translation.x = x;
  t.transform.translation.y = y;
  t.transform.rotation.w = 1.0;
  return t;
}

nav_msgs::OccupancyGrid freeGrid()
{
  nav_msgs::OccupancyGrid grid;
  grid.header.stamp = ros::Time::now();
  grid.header.frame_id = "odom";
  grid.info.width = grid.info.height = 60;
  grid.info.resolution = 0.05;
  grid.info.origin.position.x = grid.info.origin.position.y = -1.5;
  grid.info.origin.orientation.w = 1.0;
  grid.data.assign(60 * 60, 0);
  return grid;
}

std::vector<geometry_msgs::PoseStamped> straightPlan()
{
  std::vector<geometry_msgs::PoseStamped> plan;
  for (int i = 0; i <= 20; ++i)
  {
    geometry_msgs::PoseStamped p;
    p.header.frame_id = "odom";
    p.pose.position.x = 0.05 * i;
    p.pose.orientation.w = 1.0;
    plan.push_back(p);
  }
  return plan;
}

/** Run cycles until one's ~mode message arrives (the subscription needs a moment to connect). */
bool cycle(HybridPlannerROS& planner, ModeListener& mode, geometry_msgs::Twist& cmd, HybridMode& msg)
{
  const std::size_t before = mode.received();
  bool ok = false;
  for (int i = 0; i < 30; ++i)
  {
    cmd.linear.x = 9.0;
    ok = planner.computeVelocityCommands(cmd);
    if (mode.waitMoreThan(before, msg, 0.1))
      return ok;
  }
  ADD_FAILURE() << "no ~mode message";
  return ok;
}

bool isZero(const geometry_msgs::Twist& t)
{
  return t.linear.x == 0.0 && t.linear.y == 0.0 && t.angular.z == 0.0;
}
}  // namespace

TEST(HybridPlannerROS, EmptyPlanAndMissingPoseGiveZeroWithTheReason)
{
  ros::NodeHandle nh("~");
  nh.setParam("local_costmap/global_frame", "odom");
  nh.setParam("local_costmap/robot_base_frame", "base_link");
  nh.setParam("local_costmap/costmap_timeout", 0.0);
  nh.setParam("HybridPlannerROS/hybrid/mode", "dwa");
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  costmap_2d::Costmap2DROS costmap("local_costmap", buffer);
  ros::Publisher grid_pub = ros::NodeHandle().advertise<nav_msgs::OccupancyGrid>("costmap", 1, true);
  grid_pub.publish(freeGrid());
  ModeListener mode;
  HybridPlannerROS planner;
  planner.initialize("HybridPlannerROS", &buffer, &costmap);
  ASSERT_TRUE(planner.isInitialized());

  // No plan yet (or an empty one).
  ASSERT_TRUE(planner.setPlan({}));
  geometry_msgs::Twist cmd;
  HybridMode msg;
  EXPECT_FALSE(cycle(planner, mode, cmd, msg));
  EXPECT_TRUE(isZero(cmd));
  EXPECT_EQ(msg.mode, "stop");
  EXPECT_EQ(msg.reason, "bad_input");
  EXPECT_FALSE(msg.valid);
  EXPECT_NE(msg.message.find("no plan"), std::string::npos) << msg.message;

  // A plan, but tf refuses the NaN robot pose: no pose.
  tf2_ros::Buffer& tf = buffer;
  geometry_msgs::TransformStamped nan_pose = robotAt(std::numeric_limits<double>::quiet_NaN(), 0.0);
  EXPECT_FALSE(tf.setTransform(nan_pose, "test"));
  ASSERT_TRUE(planner.setPlan(straightPlan()));
  EXPECT_FALSE(cycle(planner, mode, cmd, msg));
  EXPECT_TRUE(isZero(cmd));
  EXPECT_EQ(msg.reason, "bad_input");
  EXPECT_NE(msg.message.find("robot pose"), std::string::npos) << msg.message;

  // A good pose: DWA plans (mode dwa).
  EXPECT_TRUE(tf.setTransform(robotAt(0.0, 0.0), "test", true));
  grid_pub.publish(freeGrid());
  ros::WallDuration(0.3).sleep();
  EXPECT_TRUE(planner.setPlan(straightPlan()));
  EXPECT_TRUE(cycle(planner, mode, cmd, msg)) << msg.message;
  EXPECT_EQ(msg.configured_mode, "dwa");
  EXPECT_EQ(msg.mode, "dwa");
  EXPECT_GT(msg.waypoint_count, 0u);
}
}  // namespace hybrid_local_planner

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_hybrid_planner_ros");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
