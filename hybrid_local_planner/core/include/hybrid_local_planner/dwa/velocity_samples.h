#pragma once

#include <vector>

namespace hybrid_local_planner {
namespace dwa {

/**
 * Samples of one velocity axis between `lo` and `hi` (both included): one sample when lo == hi, otherwise
 * max(2, count) evenly spaced values, with an extra 0.0 inserted between two consecutive values that straddle zero
 * strictly, and the last value set exactly to hi. When lo > hi the values run downward and no zero is inserted.
 */
std::vector<double> sampleVelocityAxis(double lo, double hi, int count);

}  // namespace dwa
}  // namespace hybrid_local_planner
