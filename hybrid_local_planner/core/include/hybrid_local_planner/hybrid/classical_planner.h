#pragma once

#include <memory>
#include <string>
#include <vector>

#include "hybrid_local_planner/costmap_view.h"
#include "hybrid_local_planner/dwa/local_planner.h"
#include "hybrid_local_planner/hybrid/sac_guard.h"
#include "hybrid_local_planner/types.h"

namespace hybrid_local_planner {
namespace hybrid {

/// The classical planner's answer for one cycle.
struct ClassicalCommand {
  /// A command was produced.
  bool valid = false;
  /// The command; zero when not valid.
  Velocity2D cmd;
  /// Why there is no command; "" when valid.
  std::string message;
  /// The goal position is reached and the planner is in its final stop/rotate phase: it drives, whatever the mode.
  bool goal_handling = false;
  /// Short name of what produced the command ("dwa", "stop_rotate", or the wrapped planner's).
  std::string source;
  /// Local plan the planner followed (for publishing); may be empty.
  Plan local_plan;
  /// The chosen trajectory's points (x, y, yaw) (for publishing); may be empty.
  std::vector<Pose2D> trajectory;
};

/**
 * The classical side of the hybrid, as a small interface: our DWA core by default (DwaClassicalPlanner); a ROS
 * adapter may implement it over another nav_core planner, which then reads costmap and pose itself and ignores
 * the inputs it does not need.
 */
class ClassicalPlanner {
 public:
  virtual ~ClassicalPlanner() = default;

  /// A new global plan (costmap frame).
  virtual void setPlan(const Plan& plan) = 0;

  /// The current plan re-expressed in the costmap frame (the transform moved); keeps the planner's state.
  virtual void updatePlan(const Plan& plan) = 0;

  /// Costmap for the next cycles (valid while they run).
  virtual void setCostmap(const CostmapView& costmap) = 0;

  /// Robot footprint (robot frame, padded).
  virtual void setFootprint(const Footprint& footprint) = 0;

  /// One cycle.
  virtual ClassicalCommand computeCommand(const Pose2D& pose, const Velocity2D& velocity) = 0;

  /// Whether the goal is reached (position, heading, stopped).
  virtual bool isGoalReached(const Pose2D& pose, const Velocity2D& velocity) = 0;

  /// Velocity and acceleration limits the SAC guard holds SAC's command to.
  virtual VelocityLimits velocityLimits() const = 0;

  /// Control period (s).
  virtual double controlPeriod() const = 0;
};

/// Our DWA core (dwa::DwaLocalPlanner) as the classical side.
class DwaClassicalPlanner : public ClassicalPlanner {
 public:
  /// @param params DWA parameters (clamped, see dwa().warnings()); @param sim_period control period (s)
  explicit DwaClassicalPlanner(const dwa::DwaParameters& params = dwa::DwaParameters{},
                               double sim_period = dwa::kDefaultSimPeriod);

  void setPlan(const Plan& plan) override;
  void updatePlan(const Plan& plan) override;
  void setCostmap(const CostmapView& costmap) override;
  void setFootprint(const Footprint& footprint) override;
  ClassicalCommand computeCommand(const Pose2D& pose, const Velocity2D& velocity) override;
  bool isGoalReached(const Pose2D& pose, const Velocity2D& velocity) override;
  VelocityLimits velocityLimits() const override;
  double controlPeriod() const override;

  /// The embedded DWA core (parameters, warnings, plan).
  dwa::DwaLocalPlanner& dwa() { return dwa_; }

  /// The embedded DWA core.
  const dwa::DwaLocalPlanner& dwa() const { return dwa_; }

  /// The DWA core's full result of the last cycle.
  const dwa::CycleResult& lastResult() const { return last_result_; }

 private:
  dwa::DwaLocalPlanner dwa_;
  dwa::CycleResult last_result_;
};

/// The guard's limits from DWA parameters.
VelocityLimits velocityLimitsOf(const dwa::DwaParameters& params);

}  // namespace hybrid
}  // namespace hybrid_local_planner
