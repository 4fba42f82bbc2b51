// The paper's closed form for (-)t and J(-), transcribed equation by equation.
// Equation numbers are the paper's (docs/design.md §4.2); R' = R^T has columns n', o', a'
// equal to the rows of R.
#include <algorithm>
#include <cmath>
#include <limits>

#include "ominus/euler.hpp"
#include "ominus/nonfinite.hpp"
#include "ominus/reference.hpp"

using namespace ominus::detail;  // lib's internals (lib/ominus/)

namespace ominus::detail::reference {

PoseResult inverse(const Pose& t, Jacobian* J_inv_t, PaperForm form) {
  if (!all_finite(t)) return invalid_input_result(J_inv_t);
  const double x = t[kX], y = t[kY], z = t[kZ];
  const double cpsi = std::cos(t[kRoll]), spsi = std::sin(t[kRoll]);
  const double ctheta = std::cos(t[kPitch]), stheta = std::sin(t[kPitch]);
  const double cphi = std::cos(t[kYaw]), sphi = std::sin(t[kYaw]);

  // R = [n o a] (eq. 4 of the paper; its entries are eq. 8 transposed).
  const double nx = cphi * ctheta, ny = sphi * ctheta, nz = -stheta;
  const double ox = cphi * stheta * spsi - sphi * cpsi;
  const double oy = sphi * stheta * spsi + cphi * cpsi;
  const double oz = ctheta * spsi;
  const double ax = cphi * stheta * cpsi + sphi * spsi;
  const double ay = sphi * stheta * cpsi - cphi * spsi;
  const double az = ctheta * cpsi;

  // R' = R^T (eq. 4 of the paper): n' = (nx, ox, ax), o' = (ny, oy, ay), a' = (nz, oz, az).
  const double npx = nx, npy = ox, npz = ax;
  const double opz = ay;
  const double apz = az;

  // Eq. 3 of the paper (docs/design.md §1.2).
  PoseResult r;
  const double xp = -(nx * x + ny * y + nz * z);
  const double yp = -(ox * x + oy * y + oz * z);
  const double zp = -(ax * x + ay * y + az * z);
  const double phip = std::atan2(npy, npx);
  const double cos_pitch = npx * std::cos(phip) + npy * std::sin(phip);
  r.pose << xp, yp, zp, canonical_angle(std::atan2(opz, apz)), std::atan2(-npz, cos_pitch), canonical_angle(phip);
  r.cos_pitch = std::clamp(cos_pitch, 0.0, 1.0);  // a distance to lock: eq. 3's form can round past 1

  const double one_minus_ax2 = 1 - ax * ax;  // (1 - a_x^2) of eq. 7 of the paper
  r.status = one_minus_ax2 > 0 ? Status::ok : Status::singular;
  if (J_inv_t == nullptr) return r;

  // Eq. 5 of the paper (docs/design.md §1.4): J = [[-R^T, N], [0, Q]].
  Jacobian& J = *J_inv_t;
  J.setZero();
  J.block<3, 3>(0, 0) << -nx, -ny, -nz,  //
      -ox, -oy, -oz,                     //
      -ax, -ay, -az;

  // Eq. 6 of the paper (docs/design.md §4.3).  The printed N(3,2) has +a_z x cos(phi); the derivative of
  // z' = -a.p with respect to theta has -a_z x cos(phi) (reports/errata.md).
  const double n32_sign = form == PaperForm::as_printed ? 1.0 : -1.0;
  J.block<3, 3>(0, 3) << 0, -nz * x * cphi - nz * y * sphi + z * ctheta, ny * x - nx * y,  //
      zp, -oz * x * cphi - oz * y * sphi + z * stheta * spsi, oy * x - ox * y,             //
      -yp, n32_sign * az * x * cphi - az * y * sphi + z * stheta * cpsi, ay * x - ax * y;

  // Eq. 7 of the paper.
  if (r.status == Status::singular) {
    J.block<3, 3>(3, 3).setConstant(std::numeric_limits<double>::quiet_NaN());
    return r;
  }
  const double d2 = one_minus_ax2, d1 = std::sqrt(one_minus_ax2);
  J.block<3, 3>(3, 3) << -nx / d2, -ox * cpsi / d2, az * ax / d2,  //
      ox / d1, -az * cphi / d1, ay / d1,                           //
      nx * ax / d2, -ay * cphi / d2, -az / d2;
  return r;
}

}  // namespace ominus::detail::reference
