// The recommended implementation: the closed form of eqs. 3-7 (corrected),
// with R's vanishing entries computed without cancellation next to the
// output's gimbal lock (inverse_rotation.hpp), c'^2 = n_x^2 + o_x^2 instead of
// 1 - a_x^2, one sine-cosine pair per angle and one division.
#include <cmath>
#include <limits>

#include "ominus/implementation.hpp"
#include "ominus/inverse_value.hpp"
#include "ominus/nonfinite.hpp"

namespace ominus::impl {
namespace {

PoseResult analytic_inverse(const Pose& t, Jacobian* J_inv_t) {
  if (!all_finite(t)) return invalid_input_result(J_inv_t);
  // Eq. 3: p' = -R^T p; the angles of R^T.
  const InverseValue v = evaluate_inverse(t);
  const SinCos r = v.roll, p = v.pitch, y = v.yaw;
  const RotationEntries& e = v.R;
  const InverseAngles& a = v.angles;
  const double x = t[kX], yy = t[kY], z = t[kZ];
  const double yp = v.pose[kY], zp = v.pose[kZ];
  const PoseResult result = pose_result(v);
  if (J_inv_t == nullptr) return result;

  Jacobian& J = *J_inv_t;
  J.setZero();
  J.block<3, 3>(0, 0) << -e.nx, -e.ny, -e.nz,  //
      -e.ox, -e.oy, -e.oz,                     //
      -e.ax, -e.ay, -e.az;
  // Eq. 6 (N(3,2) corrected): x cos(phi) + y sin(phi) is shared by column 2.
  const double xy_yaw = x * y.c + yy * y.s;
  J.block<3, 3>(0, 3) << 0, -e.nz * xy_yaw + z * p.c, e.ny * x - e.nx * yy,  //
      zp, -e.oz * xy_yaw + z * p.s * r.s, e.oy * x - e.ox * yy,              //
      -yp, -e.az * xy_yaw + z * p.s * r.c, e.ay * x - e.ax * yy;
  if (result.status == Status::singular) {
    J.block<3, 3>(3, 3).setConstant(std::numeric_limits<double>::quiet_NaN());
    return result;
  }
  // Eq. 7 with 1 - a_x^2 = c'^2.
  const double inv_c = 1 / a.cos_pitch, inv_c2 = inv_c * inv_c;
  J.block<3, 3>(3, 3) << -e.nx * inv_c2, -e.ox * r.c * inv_c2, e.az * e.ax * inv_c2,  //
      e.ox * inv_c, -e.az * y.c * inv_c, e.ay * inv_c,                                //
      e.nx * e.ax * inv_c2, -e.ay * y.c * inv_c2, -e.az * inv_c2;
  return result;
}

}  // namespace

extern const Implementation analytic;
const Implementation analytic{
    "analytic",
    "closed form, cancellation-free next to gimbal lock (recommended)",
    analytic_inverse,
    // Every entry is a short sum of accurate products: a few ulps, at any c'.
    {.rotation_ulps = 16, .rotation_lock_power = 0, .jacobian_ulps = 32, .jacobian_lock_power = 0, .min_cos_pitch = 0}};

}  // namespace ominus::impl
