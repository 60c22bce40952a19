#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <utility>
#include <vector>

#include "hybrid_local_planner/costmap_view.h"
#include "hybrid_local_planner/types.h"

namespace hybrid_local_planner {
namespace hybrid {

/// The moving-obstacle guard's settings (from HybridParameters).
struct MovingGuardOptions {
  /// Run the guard.
  bool enabled = false;
  /// Age of the earlier costmap the current one is compared with (s).
  double history = 0.4;
  /// The earlier costmap must be at least this old (s).
  double min_history = 0.15;
  /// A moving cell lies at least this far from every cell that was lethal in the earlier costmap (m).
  double min_shift = 0.15;
  /// Cells farther than this from the robot's earlier pose could not have been seen then (m).
  double sensing_range = 2.4;
  /// Speed a moving obstacle is assumed to have, in any direction (m/s).
  double obstacle_speed = 1.5;
  /// Time added to every moment of the braking path: the costmap's age and a margin for an obstacle that keeps
  /// coming after the robot stands (s).
  double anticipation = 0.6;
  /// Extra distance kept from a moving cell's reach (m).
  double clearance = 0.05;
  /// Back away when even braking at once leaves the robot within a moving cell's reach.
  bool back_off = true;
  /// Speed of backing away (m/s, > 0).
  double back_speed = 0.3;
  /// A moving cell counts only when the previous cycle had a moving cell within obstacle_speed times the time
  /// between the two cycles plus min_shift of it.
  bool confirm = true;
  /// With confirm, a moving cell counts only when it also lies at least min_shift from every moving cell of the
  /// previous cycle (the obstacle moved on; a wall face revealed behind a corner stays where it appeared).
  bool advance = true;
};

/// What the guard did in one cycle.
struct MovingGuardResult {
  /// The guard ran (enabled, an earlier costmap of the right age was kept).
  bool checked = false;
  /// Moving cells found (after the confirmation).
  int moving_cells = 0;
  /// Smallest distance from the footprint to a moving cell (m); negative when there is none.
  double gap = -1.0;
  /// The command was replaced by a stop or a back-off.
  bool replaced = false;
  /// The replacement backs away.
  bool backed_off = false;
  /// Time along the braking path at which a moving cell's reach is met (s); valid when replaced.
  double reach_time = 0.0;
  /// The command after the guard.
  Velocity2D command;
  /// What was done and why; "" when the command passed.
  std::string reason;
};

/**
 * Guards the published command against obstacles that move (a person walking at the robot shows up on a
 * laser-only costmap about a second before contact, and walks into the path after a check of the current
 * costmap). Each cycle's costmap is compared with one kept from `history` seconds before: a cell is moving
 * when it is lethal now, was not lethal then, lay within `sensing_range` of the robot's pose then, and lies at
 * least `min_shift` from every cell lethal then. A moving cell may be anywhere within obstacle_speed · (t +
 * anticipation) + clearance at time t; the command is followed for one control period and then braked at the
 * acceleration limit, and when the footprint comes within that reach before the robot stands, the command is
 * replaced by a stop, or, when even braking at once does not keep out of reach and back_off is set, by backing
 * away at back_speed if the footprint moved back is clear of lethal cells. At most the 1000 moving cells nearest
 * to the robot are checked, and the braking path is followed for at most 5 s.
 */
class MovingObstacleGuard {
 public:
  /// Forgets every kept costmap (a new goal, a restart).
  void reset();

  /**
   * One cycle: keeps a copy of `costmap` (stamped `now`, with the robot's pose) and checks `command`.
   * @param command the command the planners chose
   * @param velocity the measured velocity
   * @param pose robot pose in the costmap frame
   * @param footprint robot footprint (robot frame, padded)
   * @param costmap this cycle's costmap
   * @param now time (s)
   * @param period control period (s)
   * @param decel braking deceleration (m/s², > 0)
   * @param options the settings
   * @param check check the command; false only keeps the costmap (a cycle without a planner's command)
   */
  MovingGuardResult apply(const Velocity2D& command, const Velocity2D& velocity, const Pose2D& pose,
                          const Footprint& footprint, const CostmapView& costmap, double now, double period,
                          double decel, const MovingGuardOptions& options, bool check = true);

  /// Number of kept costmaps.
  std::size_t frames() const { return frames_.size(); }

 private:
  struct Frame {
    double stamp = 0.0;
    Pose2D pose;
    unsigned int size_x = 0;
    unsigned int size_y = 0;
    double resolution = 0.0;
    double origin_x = 0.0;
    double origin_y = 0.0;
    std::vector<std::uint8_t> costs;
  };

  void keep(const CostmapView& costmap, const Pose2D& pose, double now, double max_age);

  std::deque<Frame> frames_;
  std::vector<FootprintPoint> last_moving_;  // world points of the previous cycle's moving cells
  double last_stamp_ = 0.0;
  bool have_last_ = false;
};

/// (time, pose) along `command` held for `hold` seconds, then braked at `decel` to a stand (angular scaled down
/// with linear), in steps of at most `step` seconds, for at most 5 s.
std::vector<std::pair<double, Pose2D>> brakingPath(const Pose2D& pose, double linear, double angular, double hold,
                                                   double decel, double step = 0.05);

/// Distance from (x, y) to the convex polygon `polygon` (world frame); 0 inside.
double polygonDistance(double x, double y, const std::vector<FootprintPoint>& polygon);

/// World cell centres (x, y) of the moving cells of `now` against `before` (see MovingObstacleGuard).
std::vector<FootprintPoint> movingCells(const CostmapView& now, const CostmapView& before, const Pose2D& before_pose,
                                        double min_shift, double sensing_range);

}  // namespace hybrid
}  // namespace hybrid_local_planner
