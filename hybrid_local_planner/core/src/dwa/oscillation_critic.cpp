#include "hybrid_local_planner/dwa/oscillation_critic.h"

#include <cmath>

namespace hybrid_local_planner {
namespace dwa {

double OscillationCritic::score(const Trajectory& t) const {
  const bool forbidden = (flags_.forward_pos_only && t.xv < 0.0f) || (flags_.forward_neg_only && t.xv > 0.0f) ||
                         (flags_.strafe_pos_only && t.yv < 0.0f) || (flags_.strafe_neg_only && t.yv > 0.0f) ||
                         (flags_.rot_pos_only && t.thetav < 0.0f) || (flags_.rot_neg_only && t.thetav > 0.0f);
  return forbidden ? kForbidden : 0.0;
}

void OscillationCritic::setResetDistances(double distance, double angle) {
  reset_distance_ = distance;
  reset_angle_ = angle;
}

void OscillationCritic::reset() {
  flags_ = OscillationFlags{};
  moved_forward_ = moved_backward_ = false;
  strafed_left_ = strafed_right_ = false;
  rotated_left_ = rotated_right_ = false;
}

namespace {
/// One axis: a flip from the remembered direction sets the restriction to the new direction.
bool trackDirection(float value, bool& went_positive, bool& went_negative, bool& positive_only, bool& negative_only) {
  bool set = false;
  if (value < 0.0f) {
    if (went_positive) {
      negative_only = true;
      set = true;
    }
    went_positive = false;
    went_negative = true;
  }
  if (value > 0.0f) {
    if (went_negative) {
      positive_only = true;
      set = true;
    }
    went_negative = false;
    went_positive = true;
  }
  return set;
}
}  // namespace

bool OscillationCritic::setFlags(const Trajectory& t, double min_vel_trans) {
  bool set = trackDirection(t.xv, moved_forward_, moved_backward_, flags_.forward_pos_only, flags_.forward_neg_only);
  // Sideways and rotation directions only count while the robot is not really driving.
  if (std::fabs(static_cast<double>(t.xv)) <= min_vel_trans) {
    set = trackDirection(t.yv, strafed_left_, strafed_right_, flags_.strafe_pos_only, flags_.strafe_neg_only) || set;
    set = trackDirection(t.thetav, rotated_left_, rotated_right_, flags_.rot_pos_only, flags_.rot_neg_only) || set;
  }
  return set;
}

void OscillationCritic::update(const Float3& pose, const Trajectory& winner, double min_vel_trans) {
  if (winner.cost < 0.0) {
    return;
  }
  if (setFlags(winner, min_vel_trans)) {
    restriction_pose_ = pose;
  }
  if (flags_.any()) {
    // Differences in single precision, as the poses are held.
    const double dx = pose[0] - restriction_pose_[0];
    const double dy = pose[1] - restriction_pose_[1];
    const double dth = pose[2] - restriction_pose_[2];
    if (dx * dx + dy * dy > reset_distance_ * reset_distance_ || std::fabs(dth) > reset_angle_) {
      reset();
    }
  }
}

}  // namespace dwa
}  // namespace hybrid_local_planner
