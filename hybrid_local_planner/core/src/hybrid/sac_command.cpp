#include "hybrid_local_planner/hybrid/sac_command.h"

namespace hybrid_local_planner {
namespace hybrid {

const char* sacStatusName(SacStatus status) {
  switch (status) {
    case SacStatus::kOk:
      return "ok";
    case SacStatus::kNotAsked:
      return "not_asked";
    case SacStatus::kLate:
      return "late";
    case SacStatus::kFailed:
      return "failed";
    case SacStatus::kUnavailable:
      return "unavailable";
    case SacStatus::kRejected:
      return "rejected";
    case SacStatus::kNonFinite:
      return "non_finite";
  }
  return "unknown";
}

}  // namespace hybrid
}  // namespace hybrid_local_planner
