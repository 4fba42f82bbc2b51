// The defined result for non-finite input (docs/design.md §2.3): every output NaN,
// status invalid_input.  Shared by all implementations.
#pragma once

#include <limits>

#include "ominus/pose.hpp"

namespace ominus::detail {

// x * 0 is 0 for a finite x and NaN for NaN or +-inf: one comparison for the
// six entries, not a branch per entry.
inline bool all_finite(const Pose& t) {
  const double zero_if_finite = t[0] * 0.0 + t[1] * 0.0 + t[2] * 0.0 + t[3] * 0.0 + t[4] * 0.0 + t[5] * 0.0;
  return zero_if_finite == 0.0;
}

inline PoseResult invalid_input_result(Jacobian* J) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  if (J != nullptr) J->setConstant(nan);
  return {Pose::Constant(nan), nan, Status::invalid_input};
}

}  // namespace ominus::detail
