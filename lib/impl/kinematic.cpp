// The Jacobian from the maps between Euler-angle rates and angular velocity
// (angular_rates.hpp), a derivation independent of eqs. 5-7 of the paper (docs/design.md §4.2):
// a change of the input angles, da, turns R by [w]x R with w = E_s(a) da
// (space frame).  Then R' = R^T turns by -R^T [w]x = R^T [-w]x R R^T, i.e. by
// the body-frame velocity -w of R', so  da' = E_b(a')^-1 (-w):
//   Q = -E_b(a')^-1 E_s(a).
// And p' = -R^T p changes by R^T [w]x p = -R^T [p]x w:
//   N = -R^T [p]x E_s(a).
// The output angles and c' come from the cancellation-free entries that
// analytic uses; sin and cos of psi' are taken from psi' itself.
#include <cmath>
#include <limits>

#include "ominus/angular_rates.hpp"
#include "ominus/implementation.hpp"
#include "ominus/inverse_value.hpp"
#include "ominus/nonfinite.hpp"

using namespace ominus::detail;  // lib's internals (lib/ominus/)

namespace ominus::impl {
namespace {

PoseResult kinematic_inverse(const Pose& t, Jacobian* J_inv_t) {
  if (!all_finite(t)) return invalid_input_result(J_inv_t);
  const InverseValue v = evaluate_inverse(t);
  const RotationEntries& e = v.R;
  const InverseAngles& a = v.angles;
  const PoseResult result = pose_result(v);
  if (J_inv_t == nullptr) return result;

  Rotation Rt;  // R^T: rows n, o, a
  Rt << e.nx, e.ny, e.nz, e.ox, e.oy, e.oz, e.ax, e.ay, e.az;
  Jacobian& J = *J_inv_t;
  J.setZero();
  const Eigen::Matrix3d E_space = euler_rates_to_space_velocity(v.pitch, v.yaw);
  J.block<3, 3>(0, 0) = -Rt;
  J.block<3, 3>(0, 3) = -Rt * skew(t.head<3>()) * E_space;
  if (result.status == Status::singular) {
    J.block<3, 3>(3, 3).setConstant(std::numeric_limits<double>::quiet_NaN());
    return result;
  }
  const SinCos roll_out = sin_cos(a.roll);
  const SinCos pitch_out{-e.ax, a.cos_pitch};  // sin(theta') = -a_x, cos(theta') = c'
  J.block<3, 3>(3, 3) = (-1 / a.cos_pitch) * body_velocity_to_euler_rates_scaled(roll_out, pitch_out) * E_space;
  return result;
}

}  // namespace

extern const Implementation kinematic;
const Implementation kinematic{
    "kinematic",
    "J from the Euler-rate / angular-velocity maps: Q = -E_b(a')^-1 E_s(a)",
    kinematic_inverse,
    // The pose is analytic's (a few ulps at any c').  Q is a product of O(1)
    // factors scaled by 1/c': its absolute error is ~u/c'.  That is a few ulps
    // of |Q| except where |Q| is much smaller than 1/c', which happens when the
    // input is at its own lock too (E_s(a) is singular there, and O(1) entries
    // of Q are recovered from O(1/c') products): hence u/c' relative.
    {.rotation_ulps = 16, .rotation_lock_power = 0, .jacobian_ulps = 32, .jacobian_lock_power = 1, .min_cos_pitch = 0}};

}  // namespace ominus::impl
