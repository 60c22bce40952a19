#pragma once

#include <string>
#include <vector>

#include "hybrid_local_planner/costmap_view.h"
#include "hybrid_local_planner/dwa/dwa_planner.h"
#include "hybrid_local_planner/dwa/parameters.h"
#include "hybrid_local_planner/dwa/stop_rotate_controller.h"
#include "hybrid_local_planner/dwa/types.h"

namespace hybrid_local_planner {
namespace dwa {

/// Which controller produced a cycle's command.
enum class ControlMode {
  /// Dynamic window sampling.
  kDwa,
  /// Goal position reached: latched stop/rotate controller.
  kStopRotate,
};

/// Outcome of one control cycle.
struct CycleResult {
  /// A command was produced; false means "send zero and let the caller replan or recover".
  bool valid = false;
  /// Velocity command; zero when not valid.
  Velocity2D cmd;
  /// DWA winner's cost; -7 when DWA found nothing valid; 0 in stop/rotate mode when valid.
  double cost = -7.0;
  /// Winner's points (DWA mode only).
  std::vector<Float3> trajectory;
  /// Why the cycle failed; "" when valid.
  std::string message;
  /// Controller used.
  ControlMode mode = ControlMode::kDwa;
  /// What the stop/rotate controller did (stop/rotate mode only).
  StopRotateAction stop_rotate_action = StopRotateAction::kArrived;
  /// The cropped (and pruned) local plan the cycle used; empty in stop/rotate mode, as nothing is followed.
  Plan local_plan;
};

/// Default control period when no controller frequency is known (s).
constexpr double kDefaultSimPeriod = 0.05;

/**
 * sim_period as the DWA planner derives it: 1/controller_frequency when the parameter was found (searching up
 * the parameter tree) and is > 0, otherwise 0.05 s.
 * @param found whether controller_frequency was found
 * @param controller_frequency its value (Hz), ignored when not found
 */
double simPeriodFromControllerFrequency(bool found, double controller_frequency);

/**
 * One DWAPlannerROS control cycle without ROS: input checks, plan cropping to the local window (the
 * transformGlobalPlan rule, for a plan already in the costmap frame), optional pruning, the goal checks, and then
 * either the latched stop/rotate controller (goal position reached) or DWA. A ROS adapter only converts messages,
 * reads parameters and publishes.
 */
class DwaLocalPlanner {
 public:
  /**
   * @param params parameters; clamped to the cfg ranges (see warnings())
   * @param sim_period control period (s); a value that is not finite and positive gives 0.05 with a warning
   */
  explicit DwaLocalPlanner(const DwaParameters& params = DwaParameters{}, double sim_period = kDefaultSimPeriod);

  /// Validates and applies parameters; returns (and keeps in warnings()) one message per clamped value.
  std::vector<std::string> setParameters(DwaParameters params);

  /// Parameters in use, after clamping.
  const DwaParameters& parameters() const { return planner_.parameters(); }

  /// Warnings of the last setParameters / setSimPeriod.
  const std::vector<std::string>& warnings() const { return warnings_; }

  /// Sets the control period (s); not finite or ≤ 0 gives 0.05 with a warning (returned).
  std::vector<std::string> setSimPeriod(double sim_period);

  /// Control period in use (s).
  double simPeriod() const { return planner_.simPeriod(); }

  /// Costmap for the next cycles; its data must stay valid while they run.
  void setCostmap(const CostmapView& costmap) { planner_.setCostmap(costmap); }

  /// Footprint polygon in the robot frame, already padded.
  void setFootprint(const Footprint& footprint) { footprint_ = footprint; }

  /// Footprint polygon in use.
  const Footprint& footprint() const { return footprint_; }

  /// New global plan (costmap frame): stored as given; clears the xy latch and the oscillation flags.
  void setPlan(const Plan& plan);

  /**
   * Replaces the stored plan's poses without clearing the xy latch or the oscillation flags: for the plan given
   * to setPlan re-expressed in the costmap frame when the transform between the plan's frame and the costmap's
   * has moved. `plan` is the whole plan as set; the poses pruning has erased since setPlan are dropped from its
   * front here, so a caller never tracks the pruning.
   */
  void updateGlobalPlan(const Plan& plan);

  /// Stored global plan (pruning, when enabled, erases from its front).
  const Plan& globalPlan() const { return global_plan_; }

  /// Poses prune_plan has erased from the front of the plan since setPlan.
  std::size_t prunedPoseCount() const { return pruned_count_; }

  /// One control cycle from the robot pose and its odometry velocity.
  CycleResult computeVelocityCommands(const Pose2D& pose, const Velocity2D& velocity);

  /// As DWAPlannerROS::isGoalReached: position (latched or within tolerance), heading and stopped.
  bool isGoalReached(const Pose2D& pose, const Velocity2D& velocity);

  /**
   * The stop/rotate controller alone on the stored plan's goal, with the critics as last prepared (prepared now
   * when no cycle has prepared them yet). For reference checks; computeVelocityCommands calls it when due.
   */
  StopRotateCommand stopRotate(const Pose2D& pose, const Velocity2D& velocity);

  /// The DWA planner (critics, grids, generator).
  DwaPlanner& planner() { return planner_; }

  /// The DWA planner (critics, grids, generator).
  const DwaPlanner& planner() const { return planner_; }

  /// The stop/rotate controller.
  const LatchedStopRotateController& stopRotateController() const { return controller_; }

  /**
   * Checks the inputs of a cycle; returns "" when usable, otherwise a message naming the problem (costmap,
   * pose, velocity, footprint or plan).
   */
  std::string checkInputs(const Pose2D& pose, const Velocity2D& velocity) const;

 private:
  std::string describeFailure(const BestPath& best) const;

  DwaPlanner planner_;
  LatchedStopRotateController controller_;
  Footprint footprint_;
  Plan global_plan_;
  std::size_t pruned_count_ = 0;
  std::vector<std::string> warnings_;
};

/// Text for a control mode: "dwa" or "stop_rotate".
const char* controlModeName(ControlMode mode);

/// Text for a stop/rotate action: "arrived", "stopping" or "rotating".
const char* stopRotateActionName(StopRotateAction action);

}  // namespace dwa
}  // namespace hybrid_local_planner
