// J(-) = d((-)t)/dt in closed form (eqs. 6-7 of the paper, N(3,2) corrected: docs/design.md §4.3, §5.4)
// from the value of (-)t and what it was computed from, written once for
// S = double and for vectors of lanes.  With R's entries cancellation-free
// (inverse_rotation.hpp) and 1 - a_x^2 = c'^2, every entry is a short sum of
// accurate products: a few ulps at any distance to lock.
#pragma once

#include <limits>

#include "ominus/inverse_rotation.hpp"
#include "ominus/lanes.hpp"
#include "ominus/near_lock_angles.hpp"

namespace ominus::detail {

// The 36 entries go to put(row, column, value) as they are computed, so that
// each is stored once, where the caller wants it (a returned array copied
// afterwards costs a spill and a reload per entry).  Where c' = 0 the angle
// rows' angle columns do not exist and are NaN (the status is then singular).
// r, p, y: sines and cosines of t's angles; cos_pitch: c' of (-)t; x, yy, z:
// t's translation; yp, zp: y' and z' of (-)t.
template <class S, class Put>
void inverse_jacobian(const RotationEntriesOf<S>& e, SinCosOf<S> r, SinCosOf<S> p, SinCosOf<S> y, const S& cos_pitch,
                      const S& x, const S& yy, const S& z, const S& yp, const S& zp, Put&& put) {
  const S zero(0.0);
  // Eq. 6 of the paper (N(3,2) corrected, docs/design.md §4.3): x cos(phi) + y sin(phi) is shared by column 2.
  const S xy_yaw = x * y.c + yy * y.s;
  put(0, 0, -e.nx), put(0, 1, -e.ny), put(0, 2, -e.nz);
  put(0, 3, zero), put(0, 4, -e.nz * xy_yaw + z * p.c), put(0, 5, e.ny * x - e.nx * yy);
  put(1, 0, -e.ox), put(1, 1, -e.oy), put(1, 2, -e.oz);
  put(1, 3, zp), put(1, 4, -e.oz * xy_yaw + z * p.s * r.s), put(1, 5, e.oy * x - e.ox * yy);
  put(2, 0, -e.ax), put(2, 1, -e.ay), put(2, 2, -e.az);
  put(2, 3, -yp), put(2, 4, -e.az * xy_yaw + z * p.s * r.c), put(2, 5, e.ay * x - e.ax * yy);
  // Eq. 7 of the paper with 1 - a_x^2 = c'^2 (docs/design.md §5.4).
  const S inv_c = 1 / cos_pitch, inv_c2 = inv_c * inv_c;
  const auto exists = cos_pitch > 0;
  const auto nan_at_lock = [&](const S& value) {
    return select(exists, value, S(std::numeric_limits<double>::quiet_NaN()));
  };
  for (int row = 3; row < 6; ++row)
    for (int column = 0; column < 3; ++column) put(row, column, zero);
  put(3, 3, nan_at_lock(-e.nx * inv_c2)), put(3, 4, nan_at_lock(-e.ox * r.c * inv_c2));
  put(3, 5, nan_at_lock(e.az * e.ax * inv_c2));
  put(4, 3, nan_at_lock(e.ox * inv_c)), put(4, 4, nan_at_lock(-e.az * y.c * inv_c)), put(4, 5, nan_at_lock(e.ay * inv_c));
  put(5, 3, nan_at_lock(e.nx * e.ax * inv_c2)), put(5, 4, nan_at_lock(-e.ay * y.c * inv_c2));
  put(5, 5, nan_at_lock(-e.az * inv_c2));
}

}  // namespace ominus::detail
