// The lane vocabulary that lets one formula serve a double and a vector of
// doubles (lib/ominus/simd_*.hpp): a comparison gives a mask, select picks per
// lane, all_lanes / any_lane decide whether a rarely needed branch is taken.
// For double a mask is a bool and these are the plain branch.
#pragma once

namespace ominus::detail {

inline double select(bool mask, double if_true, double if_false) { return mask ? if_true : if_false; }
inline bool all_lanes(bool mask) { return mask; }
inline bool any_lane(bool mask) { return mask; }

// x rounded to the nearest integer (ties to even) for |x| < 2^51, without a
// library call: adding and subtracting 1.5 * 2^52 does it in any lane.
template <class S>
S round_to_integer(const S& x) {
  constexpr double kRound = 0x1.8p52;
  return (x + kRound) - kRound;
}

}  // namespace ominus::detail
