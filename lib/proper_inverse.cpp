// (-)t of the proper-Euler core 'zyz' (docs/design.md §12.8).
#include "ominus/proper_inverse.hpp"

#include <cmath>
#include <limits>

#include "ominus/euler.hpp"
#include "ominus/nonfinite.hpp"
#include "ominus/proper_euler.hpp"

namespace ominus::detail {

PoseResult proper_core_inverse(const Pose& t, Jacobian* J_inv_t) {
  if (!all_finite(t)) return invalid_input_result(J_inv_t);
  const double x = t[0], y = t[1], z = t[2];
  const double s1 = std::sin(t[3]), c1 = std::cos(t[3]);
  const double s2 = std::sin(t[4]), c2 = std::cos(t[4]);
  const double s3 = std::sin(t[5]), c3 = std::cos(t[5]);
  const Matrix3<double> R = proper_rotation_from_sines_cosines(s1, c1, s2, c2, s3, c3);
  PoseResult r;
  for (int j = 0; j < 3; ++j) r.pose[j] = -(R[0][j] * x + R[1][j] * y + R[2][j] * z);

  // An input a2 in (-pi, 0) is (a1 + pi, -a2, a3 + pi); with sigma its sign,
  // a2' = |a2|, a3' = pi - a1 and a1' = -a3 - pi, or -a1 and -a3 (+0 for -0).
  const double sigma = s2 < 0 ? -1.0 : 1.0;
  const bool at_lock = s2 == 0;
  r.cos_pitch = std::abs(s2);
  r.status = at_lock ? Status::singular : Status::ok;
  r.pose[4] = std::atan2(r.cos_pitch, c2) + 0.0;
  if (at_lock) {  // R^T = Rz(-(a1 + a3)): the rule a3' = 0 (docs/design.md §12.3)
    r.pose[3] = canonical_angle(std::atan2(-(s1 * c3 + c1 * s3), c1 * c3 - s1 * s3)) + 0.0;
    r.pose[5] = 0.0;
  } else {
    r.pose[3] = canonical_angle(std::atan2(sigma * s3, -sigma * c3)) + 0.0;
    r.pose[5] = canonical_angle(std::atan2(sigma * s1, -sigma * c1)) + 0.0;
  }

  if (J_inv_t != nullptr) {
    Jacobian& J = *J_inv_t;
    const double px = r.pose[0], py = r.pose[1];
    // w = Ry(a2)^T Rz(a3)^T p, whose x and z the a2 column needs.
    const double u1 = c3 * x + s3 * y;
    const double wx = c2 * u1 - s2 * z, wz = s2 * u1 + c2 * z;
    for (int j = 0; j < 3; ++j) {
      for (int i = 0; i < 3; ++i) J(j, i) = -R[i][j];
      J(j, 5) = R[1][j] * x - R[0][j] * y;  // R^T (e_z x p)
    }
    J(0, 3) = py, J(1, 3) = -px, J(2, 3) = 0;              // p' x e_z
    J(0, 4) = c1 * wz, J(1, 4) = -s1 * wz, J(2, 4) = -wx;  // Rz(a1)^T (e_y x w)
    J.block<3, 3>(3, 0).setZero();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double minus_one = at_lock ? nan : -1.0, zero = at_lock ? nan : 0.0;
    J(3, 3) = zero, J(3, 4) = zero, J(3, 5) = minus_one;
    J(4, 3) = zero, J(4, 4) = at_lock ? nan : sigma, J(4, 5) = zero;
    J(5, 3) = minus_one, J(5, 4) = zero, J(5, 5) = zero;
  }
  return r;
}

}  // namespace ominus::detail
