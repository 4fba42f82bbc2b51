// Euler angles of R^T from R's entries, as accurate as the entries are: the
// output angles (psi', theta', phi') of (-)t and c' = cos(theta').
#pragma once

#include <array>
#include <cmath>

#include "ominus/euler.hpp"
#include "ominus/inverse_rotation.hpp"
#include "ominus/transcendentals.hpp"

namespace ominus::detail {

template <class S>
struct InverseAnglesOf {
  S roll, pitch, yaw;
  S cos_pitch;  // c' = |(n_x, o_x)|, relatively accurate when n_x, o_x are
};
using InverseAngles = InverseAnglesOf<double>;

// c' = cos(theta') of (-)t: |(n_x, o_x)|, from t's R.
template <class S>
S cos_pitch_of_inverse(const RotationEntriesOf<S>& e) {
  using std::sqrt;
  return sqrt(e.nx * e.nx + e.ox * e.ox);
}

// The angles from R's entries and c' (cos_pitch_of_inverse): a caller with work that
// needs c' only (J(-)) can put it before this call, where it fills the wait
// on the atan2s' long chain instead of coming after it.
template <class Math = OneAtATime, class S>
InverseAnglesOf<S> inverse_angles(const RotationEntriesOf<S>& e, const S& cos_pitch) {
  // At lock only psi' -+ phi' is determined: take phi' = 0; then
  // R^T = Ry(+-pi/2) Rx(psi') has (R^T)_22 = cos(psi'), (R^T)_23 = -sin(psi').
  const auto at_lock = cos_pitch == 0;
  // The three atan2s together (transcendentals.hpp): yaw' unless at lock, roll', pitch'.
  const std::array<S, 3> angle = Math::atan2_of(std::array<S, 3>{e.ox, select(at_lock, -e.oz, e.ay), -e.ax},
                                                std::array<S, 3>{e.nx, select(at_lock, e.oy, e.az), cos_pitch});
  return {canonical_angle(angle[1]), angle[2], select(at_lock, S(0.0), canonical_angle(angle[0])), cos_pitch};
}

template <class Math = OneAtATime, class S>
InverseAnglesOf<S> inverse_angles(const RotationEntriesOf<S>& e) {
  return inverse_angles<Math>(e, cos_pitch_of_inverse(e));
}

}  // namespace ominus::detail
