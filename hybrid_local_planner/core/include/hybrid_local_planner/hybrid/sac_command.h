#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include "hybrid_local_planner/costmap_view.h"
#include "hybrid_local_planner/types.h"

namespace hybrid_local_planner {
namespace hybrid {

/// Clock of the SAC deadline.
using SacClock = std::chrono::steady_clock;

/// What SAC is asked each cycle: the fields of the SacCommand service request.
struct SacRequest {
  /// Local costmap. The cells are valid only during SacCommandSource::submit(); a source that needs them later
  /// (another thread, a message) copies them there.
  CostmapView costmap;
  /// Robot pose, costmap frame.
  Pose2D pose;
  /// Current velocity (vx and vth are used).
  Velocity2D velocity;
  /// Goal waypoint, costmap frame (on the costmap).
  double goal_x = 0.0;
  /// Goal waypoint, costmap frame (on the costmap).
  double goal_y = 0.0;
  /// Cycle number of the request, counting from 1.
  std::uint64_t sequence = 0;
};

/// State of a SAC answer.
enum class SacStatus {
  /// A finite command arrived before the deadline.
  kOk,
  /// SAC was not asked this cycle (forced dwa mode, bad input, no waypoints).
  kNotAsked,
  /// No answer by the deadline (also an answer that arrived after it).
  kLate,
  /// The source failed (transport error, exception).
  kFailed,
  /// No source, or its service is not available.
  kUnavailable,
  /// The source answered that it refused the request (e.g. the service's success = false).
  kRejected,
  /// The answer has a NaN or infinite value.
  kNonFinite,
};

/// SAC's answer to one request.
struct SacReply {
  /// State of the answer; the command is meaningful only for kOk.
  SacStatus status = SacStatus::kFailed;
  /// Linear velocity (m/s).
  double linear = 0.0;
  /// Angular velocity (rad/s).
  double angular = 0.0;
  /// Why the answer is not ok (or a note from the source); "" when there is nothing to say.
  std::string message;
  /// Inference time the source reports (s); 0 when it does not report one.
  double inference_time_s = 0.0;
};

/**
 * Where SAC commands come from, without knowing how: the ROS plugin implements it over the SacCommand service,
 * the simulator with the in-process policy, the tests with fakes.
 *
 * Per cycle the planner calls submit() once at the start, then computes DWA, then calls await() once with the
 * cycle's deadline. await() must return by the deadline (kLate when nothing came); the planner also treats an
 * answer that returns after the deadline as late. Neither call may throw; the planner turns an exception into
 * kFailed anyway. A request that was not answered in its cycle is dropped: the next submit() replaces it.
 */
class SacCommandSource {
 public:
  virtual ~SacCommandSource() = default;

  /// Sends the request (or starts computing it). Errors are reported by the following await().
  virtual void submit(const SacRequest& request) = 0;

  /// The answer to the last submitted request, waiting for it at most until `deadline`.
  virtual SacReply await(SacClock::time_point deadline) = 0;
};

/// "ok", "not_asked", "late", "failed", "unavailable", "rejected" or "non_finite".
const char* sacStatusName(SacStatus status);

}  // namespace hybrid
}  // namespace hybrid_local_planner
