// How the formulas of (-)t take their sines, cosines and atan2s: a policy
// (`Math` in inverse_value.hpp, inverse_rotation.hpp, near_lock_angles.hpp), so
// that one code path serves every backend.  The formulas ask for the input
// angles' three sine-cosine pairs together and for the output's three atan2s
// together, so that a backend can take each three in one vector call
// (FourLanes, vector_math.hpp).
#pragma once

#include <array>
#include <cmath>

#include "ominus/angular_rates.hpp"

namespace ominus::detail {

// One call per angle: glibc's sin, cos and atan2 for double (the plain path),
// the kernel's vector functions for a vector of lanes (simd_*.cpp, found by
// argument-dependent lookup), one lane per pose.
struct OneAtATime {
  template <class S>
  static SinCosOf<S> sin_cos_of(const S& angle) {
    return sin_cos(angle);
  }
  template <class S>
  static std::array<SinCosOf<S>, 3> sin_cos_of(const S& a, const S& b, const S& c) {
    return {sin_cos(a), sin_cos(b), sin_cos(c)};
  }
  // atan2(y[k], x[k]) for k = 0, 1, 2.
  template <class S>
  static std::array<S, 3> atan2_of(const std::array<S, 3>& y, const std::array<S, 3>& x) {
    using std::atan2;
    return {atan2(y[0], x[0]), atan2(y[1], x[1]), atan2(y[2], x[2])};
  }
};

}  // namespace ominus::detail
