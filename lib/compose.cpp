// Closed-form compounding and its Jacobians.
//
// Position: p3 = R1 p2 + p1.  A change of the angles of t1 moves R1 by
// [w_s]x R1 with w_s = E_s(a1) da1, so dp3 = w_s x (R1 p2) and
//   d p3 / d a1 = -[R1 p2]x E_s(a1),   d p3 / d p1 = I,   d p3 / d p2 = R1.
// Angles: R3 = R1 R2.  A space-frame change of R1 is a space-frame change of
// R3, a body-frame change of R2 is a body-frame change of R3, hence
//   d a3 / d a1 = E_s(a3)^-1 E_s(a1),   d a3 / d a2 = E_b(a3)^-1 E_b(a2).
#include "ominus/compose.hpp"

#include <cmath>
#include <limits>

#include "ominus/angular_rates.hpp"
#include "ominus/euler.hpp"
#include "ominus/nonfinite.hpp"
#include "ominus/rotation.hpp"

namespace ominus {
PoseResult compose(const Pose& t1, const Pose& t2, Jacobian* J_compose_t1, Jacobian* J_compose_t2) {
  if (!all_finite(t1) || !all_finite(t2)) {
    if (J_compose_t2 != nullptr) invalid_input_result(J_compose_t2);
    return invalid_input_result(J_compose_t1);
  }
  const SinCos pitch1 = sin_cos(t1[kPitch]), yaw1 = sin_cos(t1[kYaw]);
  const SinCos roll2 = sin_cos(t2[kRoll]), pitch2 = sin_cos(t2[kPitch]);
  const Rotation R1 = rotation_of(t1);
  const Rotation R3 = R1 * rotation_of(t2);
  const Translation R1p2 = R1 * t2.head<3>();
  const EulerAngles<double> a3 = euler_from_rotation(to_array(R3));

  PoseResult r;
  r.pose << R1p2 + t1.head<3>(), a3.roll, a3.pitch, a3.yaw;
  r.cos_pitch = cos_pitch_of(to_array(R3));
  r.status = r.cos_pitch > 0 ? Status::ok : Status::singular;

  const SinCos roll3 = sin_cos(a3.roll), pitch3 = sin_cos(a3.pitch), yaw3 = sin_cos(a3.yaw);
  const double inv_cos3 = r.status == Status::ok ? 1 / r.cos_pitch : std::numeric_limits<double>::quiet_NaN();
  if (J_compose_t1 != nullptr) {
    Jacobian& J = *J_compose_t1;
    J.setZero();
    J.block<3, 3>(0, 0).setIdentity();
    const Eigen::Matrix3d Es1 = euler_rates_to_space_velocity(pitch1, yaw1);
    J.block<3, 3>(0, 3) = -skew(R1p2) * Es1;
    J.block<3, 3>(3, 3) = inv_cos3 * space_velocity_to_euler_rates_scaled(pitch3, yaw3) * Es1;
  }
  if (J_compose_t2 != nullptr) {
    Jacobian& J = *J_compose_t2;
    J.setZero();
    J.block<3, 3>(0, 0) = R1;
    J.block<3, 3>(3, 3) =
        inv_cos3 * body_velocity_to_euler_rates_scaled(roll3, pitch3) * euler_rates_to_body_velocity(roll2, pitch2);
  }
  return r;
}

}  // namespace ominus
