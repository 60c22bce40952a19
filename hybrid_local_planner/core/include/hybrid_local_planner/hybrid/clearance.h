#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "hybrid_local_planner/costmap_view.h"
#include "hybrid_local_planner/hybrid/waypoints.h"
#include "hybrid_local_planner/types.h"

namespace hybrid_local_planner {
namespace hybrid {

/// Which cells block: the clearance detector, the SAC goal choice and the guard's rollout share this rule.
struct BlockingRule {
  /// A cell blocks when its cost is at least this (253 = inscribed). Unknown cells follow unknown_is_blocked.
  std::uint8_t cost_threshold = 253;
  /// Unknown cells (255) block.
  bool unknown_is_blocked = false;

  /// Whether a cell of cost `cost` blocks.
  bool blocks(std::uint8_t cost) const {
    if (cost == cost_values::kNoInformation) {
      return unknown_is_blocked;
    }
    return cost >= cost_threshold;
  }
};

/// Whether the cell under world point (x, y) blocks; a point off the costmap does not (nothing is known there).
bool pointBlocked(const CostmapView& costmap, const BlockingRule& rule, double x, double y);

/// A point of the traced path: robot position first, then the waypoints.
struct PathPoint {
  /// x position (m).
  double x = 0.0;
  /// y position (m).
  double y = 0.0;
};

/// Outcome of one clearance check.
struct ClearanceVerdict {
  /// A check ran (there were waypoints); when false, blocked is false and nothing else is filled.
  bool checked = false;
  /// Some traced cell blocks.
  bool blocked = false;
  /// The traced polyline: robot position, then each waypoint.
  std::vector<PathPoint> path;
  /// Length of the polyline (m).
  double path_length = 0.0;
  /// Centre of the first blocking cell along the path (valid when blocked).
  PathPoint first_blocked;
  /// Distance along the polyline to the first blocking cell (its centre projected on the segment) (m).
  double blocked_distance = 0.0;
  /// Distance along the polyline to the last cell of the first run of blocking cells (m).
  double blocked_stretch_end = 0.0;
  /// Cost of the first blocking cell.
  std::uint8_t blocked_cost = 0;
  /// Index of the polyline segment holding the first blocking cell (0: robot -> first waypoint).
  std::size_t blocked_segment = 0;
  /// Number of cells traced (a cell shared by two segments counts once per segment).
  std::size_t cells_traced = 0;
};

/**
 * The seed's clearance detector: the polyline robot -> w1 -> ... -> wN traced cell by cell (Bresenham lines
 * between the cells of consecutive points, both ends included) on the costmap; blocked when any traced cell
 * blocks under `rule`. The robot's own cell counts. Points off the costmap end the trace (the waypoints lie on
 * it by construction). Not checked when there are no waypoints or the robot is off the costmap.
 */
ClearanceVerdict checkClearance(const CostmapView& costmap, const Pose2D& robot, const WaypointSet& waypoints,
                                const BlockingRule& rule);

}  // namespace hybrid
}  // namespace hybrid_local_planner
