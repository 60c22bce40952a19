#include "hybrid_local_planner/ros/sac_planner_ros.h"

#include <pluginlib/class_list_macros.hpp>

PLUGINLIB_EXPORT_CLASS(hybrid_local_planner::SACPlannerROS, nav_core::BaseLocalPlanner)

namespace hybrid_local_planner
{
namespace
{
const hybrid::PlannerMode kSacMode = hybrid::PlannerMode::kSac;
}

SACPlannerROS::SACPlannerROS() : HybridPlannerROS("SACPlannerROS", &kSacMode)
{
}
}  // namespace hybrid_local_planner
