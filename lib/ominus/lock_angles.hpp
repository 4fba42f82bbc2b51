// Euler angles of R^T from R's entries, as accurate as the entries are: the
// output angles (psi', theta', phi') of (-)t and c' = cos(theta').
#pragma once

#include <cmath>

#include "ominus/euler.hpp"
#include "ominus/inverse_rotation.hpp"

namespace ominus {

struct InverseAngles {
  double roll, pitch, yaw;
  double cos_pitch;  // c' = |(n_x, o_x)|, relatively accurate when n_x, o_x are
};

inline InverseAngles inverse_angles(const RotationEntries& e) {
  const double cos_pitch = std::sqrt(e.nx * e.nx + e.ox * e.ox);
  const double pitch = std::atan2(-e.ax, cos_pitch);
  if (cos_pitch == 0) {
    // At lock only psi' -+ phi' is determined: take phi' = 0; then
    // R^T = Ry(+-pi/2) Rx(psi') has (R^T)_22 = cos(psi'), (R^T)_23 = -sin(psi').
    return {canonical_angle(std::atan2(-e.oz, e.oy)), pitch, 0.0, 0.0};
  }
  return {canonical_angle(std::atan2(e.ay, e.az)), pitch, canonical_angle(std::atan2(e.ox, e.nx)), cos_pitch};
}

}  // namespace ominus
