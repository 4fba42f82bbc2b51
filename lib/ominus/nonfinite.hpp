// The defined result for non-finite input (design notes §2): every output NaN,
// status invalid_input.  Shared by all implementations.
#pragma once

#include <limits>

#include "ominus/pose.hpp"

namespace ominus {

inline bool all_finite(const Pose& t) { return t.allFinite(); }

inline PoseResult invalid_input_result(Jacobian* J) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  if (J != nullptr) J->setConstant(nan);
  return {Pose::Constant(nan), nan, Status::invalid_input};
}

}  // namespace ominus
