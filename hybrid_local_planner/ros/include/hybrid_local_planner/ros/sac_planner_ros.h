/**
 * @file sac_planner_ros.h
 * @brief hybrid_local_planner/SACPlannerROS: SACPlanner alone, as a move_base plugin.
 *
 * The hybrid planner in its forced `sac` mode: SAC drives every cycle, with the same
 * waypoints and SAC goal choice as the hybrid, so that "SAC alone" and the hybrid are compared
 * on equal terms. DWA still runs: its stop/rotate phase handles the goal at the end of the
 * plan, and when SAC's answer is unusable the robot stops (there is no classical fallback in
 * this mode) and ~/<name>/mode says why. Parameters and topics are HybridPlannerROS's; the
 * `hybrid/mode` parameter is ignored.
 */
#ifndef HYBRID_LOCAL_PLANNER_ROS_SAC_PLANNER_ROS_H
#define HYBRID_LOCAL_PLANNER_ROS_SAC_PLANNER_ROS_H

#include "hybrid_local_planner/ros/hybrid_planner_ros.h"

namespace hybrid_local_planner
{
/** @brief SACPlanner through the SacCommand service, with the hybrid's waypoints and goal choice. */
class SACPlannerROS : public HybridPlannerROS
{
public:
  SACPlannerROS();
};
}  // namespace hybrid_local_planner

#endif  // HYBRID_LOCAL_PLANNER_ROS_SAC_PLANNER_ROS_H
