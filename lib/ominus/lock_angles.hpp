// Euler angles of R^T from R's entries, as accurate as the entries are: the
// output angles (psi', theta', phi') of (-)t and c' = cos(theta').
#pragma once

#include <cmath>

#include "ominus/euler.hpp"
#include "ominus/inverse_rotation.hpp"

namespace ominus {

template <class S>
struct InverseAnglesOf {
  S roll, pitch, yaw;
  S cos_pitch;  // c' = |(n_x, o_x)|, relatively accurate when n_x, o_x are
};
using InverseAngles = InverseAnglesOf<double>;

template <class S>
InverseAnglesOf<S> inverse_angles(const RotationEntriesOf<S>& e) {
  using std::atan2;
  using std::sqrt;
  // (Yaw first: its atan2 does not wait for the square root, which then runs
  // while it does.)
  const S yaw_unless_lock = canonical_angle(atan2(e.ox, e.nx));
  const S cos_pitch = sqrt(e.nx * e.nx + e.ox * e.ox);
  // At lock only psi' -+ phi' is determined: take phi' = 0; then
  // R^T = Ry(+-pi/2) Rx(psi') has (R^T)_22 = cos(psi'), (R^T)_23 = -sin(psi').
  const auto at_lock = cos_pitch == 0;
  const S roll = canonical_angle(atan2(select(at_lock, -e.oz, e.ay), select(at_lock, e.oy, e.az)));
  const S pitch = atan2(-e.ax, cos_pitch);
  return {roll, pitch, select(at_lock, S(0.0), yaw_unless_lock), cos_pitch};
}

}  // namespace ominus
