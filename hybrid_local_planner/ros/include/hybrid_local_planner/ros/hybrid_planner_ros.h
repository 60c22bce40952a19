/**
 * @file hybrid_planner_ros.h
 * @brief hybrid_local_planner/HybridPlannerROS: the paper's hybrid local planner for move_base.
 *
 * A thin adapter over hybrid::HybridPlanner. Every cycle it runs our DWA and asks SACPlanner
 * (the SacCommand service, through a persistent client with a deadline) for a command, checks
 * whether the path through the next waypoints is blocked, filters that verdict, and publishes
 * DWA's command while the path is clear and SAC's while it is blocked. A late, failed, rejected
 * or non-finite SAC answer, or no service, falls back to DWA's command for that cycle: logged
 * once per outage, counted and published on ~/<name>/mode.
 *
 * Parameters:
 * - ~/<name>/...: every DWAPlanner.cfg parameter, names and defaults unchanged (a DWAPlannerROS
 *   block works under the new name), plus DWAPlannerROS's private ones (odom_topic, ...).
 * - ~/<name>/hybrid/...: the hybrid's own (cfg/HybridPlanner.cfg, dynamic_reconfigure).
 * - ~/<name>/classical_planner (string, ""): empty runs our DWA core; a pluginlib name (e.g.
 *   "dwa_local_planner/DWAPlannerROS") runs that nav_core planner instead (see
 *   nav_core_classical_planner.h for what the cycle then takes from it).
 *
 * Topics under ~/<name>/: mode (HybridMode), waypoints and clearance_path (nav_msgs/Path),
 * blocked_point (PointStamped), sac_goal (PoseStamped), global_plan and local_plan (DWA's),
 * parameter_warnings (std_msgs/String, latched).
 */
#ifndef HYBRID_LOCAL_PLANNER_ROS_HYBRID_PLANNER_ROS_H
#define HYBRID_LOCAL_PLANNER_ROS_HYBRID_PLANNER_ROS_H

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <costmap_2d/costmap_2d_ros.h>
#include <dynamic_reconfigure/server.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Twist.h>
#include <hybrid_local_planner/DWAPlannerConfig.h>
#include <hybrid_local_planner/HybridPlannerConfig.h>
#include <nav_core/base_local_planner.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>

#include "hybrid_local_planner/hybrid/hybrid_planner.h"
#include "hybrid_local_planner/ros/dwa_parameters_ros.h"
#include "hybrid_local_planner/ros/hybrid_debug_publisher.h"
#include "hybrid_local_planner/ros/local_planner_inputs.h"
#include "hybrid_local_planner/ros/nav_core_classical_planner.h"
#include "hybrid_local_planner/ros/sac_service_client.h"

namespace hybrid_local_planner
{
/** @brief The hybrid DWA / SACPlanner local planner as a move_base plugin. */
class HybridPlannerROS : public nav_core::BaseLocalPlanner
{
public:
  HybridPlannerROS();
  ~HybridPlannerROS() override;

  /** @copydoc nav_core::BaseLocalPlanner::initialize */
  void initialize(std::string name, tf2_ros::Buffer* tf, costmap_2d::Costmap2DROS* costmap_ros) override;

  /** @copydoc nav_core::BaseLocalPlanner::setPlan */
  bool setPlan(const std::vector<geometry_msgs::PoseStamped>& plan) override;

  /**
   * @brief One hybrid cycle. Returns within sac_timeout of its start plus DWA's own time.
   * On false cmd_vel is zero and ~/<name>/mode says why. The caller holds the costmap's lock.
   */
  bool computeVelocityCommands(geometry_msgs::Twist& cmd_vel) override;

  /** @copydoc nav_core::BaseLocalPlanner::isGoalReached */
  bool isGoalReached() override;

  /** @brief Whether initialize() has run. */
  bool isInitialized() const
  {
    return initialized_;
  }

protected:
  /**
   * @param label Name in log lines ("HybridPlannerROS").
   * @param forced_mode When set, the mode parameter is ignored and this mode is used.
   */
  HybridPlannerROS(std::string label, const hybrid::PlannerMode* forced_mode);

private:
  void reconfigureDwa(DWAPlannerConfig& config, uint32_t level);
  void reconfigureHybrid(HybridPlannerConfig& config, uint32_t level);
  void applyHybridParameters(hybrid::HybridParameters params);
  /** The cycle's inputs into the core; "" or the reason they are unusable. */
  std::string prepareCycle(CycleInputs& inputs);
  void publishPlans(const hybrid::HybridDecision& decision);
  /** Log what the decision says needs saying: mode switches, outages, failures (each throttled by its text). */
  void logDecision(const hybrid::HybridDecision& decision);
  void warnThrottled(const std::string& text);
  hybrid::HybridDecision failedDecision(const std::string& reason);
  void publishParameterWarnings();

  std::string label_;
  bool has_forced_mode_;
  hybrid::PlannerMode forced_mode_;
  bool initialized_;
  std::string name_;
  tf2_ros::Buffer* tf_;
  costmap_2d::Costmap2DROS* costmap_ros_;
  ros::Publisher parameter_warnings_pub_;
  std::unique_ptr<LocalPlannerInputs> inputs_;
  std::unique_ptr<PlanPublisher> plan_publisher_;
  std::unique_ptr<HybridDebugPublisher> debug_;
  std::unique_ptr<dynamic_reconfigure::Server<DWAPlannerConfig>> dwa_reconfigure_;
  std::unique_ptr<dynamic_reconfigure::Server<HybridPlannerConfig>> hybrid_reconfigure_;
  DWAPlannerConfig dwa_default_config_;
  HybridPlannerConfig hybrid_default_config_;
  bool have_dwa_default_ = false;
  bool have_hybrid_default_ = false;
  DwaPrivateParameters private_params_;
  std::vector<std::string> startup_warnings_;
  std::vector<std::string> dwa_warnings_;
  std::vector<std::string> hybrid_warnings_;

  std::mutex mutex_;
  hybrid::DwaClassicalPlanner* dwa_;          ///< owned by planner_; null when another planner is wrapped
  NavCoreClassicalPlanner* wrapped_;          ///< owned by planner_; null with our DWA
  std::unique_ptr<hybrid::HybridPlanner> planner_;
  std::shared_ptr<SacServiceClient> sac_client_;
  bool has_plan_ = false;
  hybrid::Driver last_driver_;
  std::map<std::string, ros::WallTime> last_logged_;
};
}  // namespace hybrid_local_planner

#endif  // HYBRID_LOCAL_PLANNER_ROS_HYBRID_PLANNER_ROS_H
