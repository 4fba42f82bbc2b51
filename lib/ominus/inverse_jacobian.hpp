// J(-) = d((-)t)/dt in closed form (eqs. 6-7 of the seed, N(3,2) corrected)
// from the value of (-)t and what it was computed from, written once for
// S = double and for vectors of lanes.  With R's entries cancellation-free
// (inverse_rotation.hpp) and 1 - a_x^2 = c'^2, every entry is a short sum of
// accurate products: a few ulps at any distance to lock.
#pragma once

#include <array>
#include <limits>

#include "ominus/inverse_rotation.hpp"
#include "ominus/lanes.hpp"
#include "ominus/lock_angles.hpp"

namespace ominus {

// Row-major: entry (i, j) at [6 i + j].  Where c' = 0 the angle rows' angle
// columns do not exist and are NaN (the status is then singular).
// r, p, y: sines and cosines of t's angles; x, yy, z: t's translation; yp, zp:
// y' and z' of (-)t.
template <class S>
std::array<S, 36> inverse_jacobian(const RotationEntriesOf<S>& e, SinCosOf<S> r, SinCosOf<S> p, SinCosOf<S> y,
                                   const InverseAnglesOf<S>& a, const S& x, const S& yy, const S& z, const S& yp,
                                   const S& zp) {
  const S zero(0.0);
  // Eq. 6 (N(3,2) corrected): x cos(phi) + y sin(phi) is shared by column 2.
  const S xy_yaw = x * y.c + yy * y.s;
  // Eq. 7 with 1 - a_x^2 = c'^2.
  const S inv_c = 1 / a.cos_pitch, inv_c2 = inv_c * inv_c;
  const auto exists = a.cos_pitch > 0;
  const auto nan_at_lock = [&](const S& value) {
    return select(exists, value, S(std::numeric_limits<double>::quiet_NaN()));
  };
  // clang-format off
  return {-e.nx, -e.ny, -e.nz, zero, -e.nz * xy_yaw + z * p.c,       e.ny * x - e.nx * yy,
          -e.ox, -e.oy, -e.oz, zp,   -e.oz * xy_yaw + z * p.s * r.s, e.oy * x - e.ox * yy,
          -e.ax, -e.ay, -e.az, -yp,  -e.az * xy_yaw + z * p.s * r.c, e.ay * x - e.ax * yy,
          zero, zero, zero,
          nan_at_lock(-e.nx * inv_c2), nan_at_lock(-e.ox * r.c * inv_c2), nan_at_lock(e.az * e.ax * inv_c2),
          zero, zero, zero,
          nan_at_lock(e.ox * inv_c), nan_at_lock(-e.az * y.c * inv_c), nan_at_lock(e.ay * inv_c),
          zero, zero, zero,
          nan_at_lock(e.nx * e.ax * inv_c2), nan_at_lock(-e.ay * y.c * inv_c2), nan_at_lock(-e.az * inv_c2)};
  // clang-format on
}

}  // namespace ominus
