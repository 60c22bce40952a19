#pragma once

#include <string>

#include "hybrid_local_planner/costmap_view.h"
#include "hybrid_local_planner/types.h"

namespace hybrid_local_planner {
namespace geometry {

/// True when all three values are finite.
bool allFinite(double a, double b, double c);

/**
 * The checks every planner cycle makes before planning: a costmap with cells, a positive finite resolution and a
 * finite origin, a finite pose and a finite velocity. Returns "" when they hold, otherwise the reason in words.
 */
std::string checkCycleInputs(const CostmapView& costmap, const Pose2D& pose, const Velocity2D& velocity);

}  // namespace geometry
}  // namespace hybrid_local_planner
