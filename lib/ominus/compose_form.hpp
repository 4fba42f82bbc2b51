// The closed form of t1 (+) t2 = (R1 p2 + p1, angles of R1 R2) and its
// Jacobians J1 = d/dt1, J2 = d/dt2, shared by every implementation of (+).
// They differ only in how they take the output angles from R3 = R1 R2 and the
// sines and cosines J's angle rows need (the `Output` argument).
//
// Position: p3 = R1 p2 + p1.  A change of the angles of t1 moves R1 by
// [w_s]x R1 with w_s = E_s(a1) da1, so dp3 = w_s x (R1 p2) and
//   d p3 / d a1 = -[R1 p2]x E_s(a1),   d p3 / d p1 = I,   d p3 / d p2 = R1.
// Angles: R3 = R1 R2.  A space-frame change of R1 is a space-frame change of
// R3, a body-frame change of R2 is a body-frame change of R3, hence
//   d a3 / d a1 = E_s(a3)^-1 E_s(a1),   d a3 / d a2 = E_b(a3)^-1 E_b(a2).
// Multiplied out (angular_rates.hpp), with c, s of each pitch, C1, S1 the cos
// and sin of yaw3 - yaw1 and C2, S2 those of roll3 - roll2:
//   d a3 / d a1 = [c1 C1, S1, 0;  -c3 c1 S1, c3 C1, 0;  s3 c1 C1 - c3 s1, s3 S1, c3] / c3
//   d a3 / d a2 = [c3, s3 S2, s3 c2 C2 - c3 s2;  0, c3 C2, -c3 c2 S2;  0, S2, c2 C2] / c3
// (rows roll3, pitch3, yaw3).  Next to the output's lock S1 / c3 and S2 / c3
// are O(1) where the input is at its own lock too: S1, S2 must then be
// accurate relative to c3, which sines of the rounded yaw3, roll3 are not.
#pragma once

#include <algorithm>
#include <limits>

#include "ominus/angular_rates.hpp"
#include "ominus/euler.hpp"
#include "ominus/nonfinite.hpp"
#include "ominus/pose.hpp"
#include "ominus/rotation.hpp"
#include "ominus/transcendentals.hpp"

namespace ominus {

// The output angles, and what J's angle rows need of them: sin and cos of
// pitch3 (cos_pitch = c3 >= 0, 0 at the output's lock: status singular, no J
// rows), and cos and sin of yaw3 - yaw1 and of roll3 - roll2.
struct ComposeOutput {
  EulerAngles<double> angles;
  SinCos pitch;
  SinCos yaw_from_yaw1, roll_from_roll2;  // {S1, C1}, {S2, C2}
  double cos_pitch;
};

// The sines and cosines of a pose's three angles, each taken once.
struct AngleSinCos {
  SinCos roll, pitch, yaw;
};
// Math: how the sines and cosines are taken (transcendentals.hpp), three at a time.
template <class Math = OneAtATime>
AngleSinCos sin_cos_of_angles(const Pose& t) {
  const auto [roll, pitch, yaw] = Math::sin_cos_of(t[kRoll], t[kPitch], t[kYaw]);
  return {roll, pitch, yaw};
}
inline Rotation rotation_of(const AngleSinCos& a) {
  return to_eigen(rotation_from_sines_cosines(a.roll.s, a.roll.c, a.pitch.s, a.pitch.c, a.yaw.s, a.yaw.c));
}

// output(t1, t2, R3, a1, a2) -> ComposeOutput, R3 = R1 R2 as plain double
// products, a1 and a2 the inputs' sines and cosines, taken through Math.
template <class Math = OneAtATime, class Output>
PoseResult compose_closed_form(const Pose& t1, const Pose& t2, Jacobian* J1, Jacobian* J2, Output&& output) {
  if (!all_finite(t1) || !all_finite(t2)) {
    if (J2 != nullptr) invalid_input_result(J2);
    return invalid_input_result(J1);
  }
  const AngleSinCos a1 = sin_cos_of_angles<Math>(t1), a2 = sin_cos_of_angles<Math>(t2);
  const Rotation R1 = rotation_of(a1);
  const Translation R1p2 = R1 * t2.head<3>();
  const ComposeOutput out = output(t1, t2, Rotation(R1 * rotation_of(a2)), a1, a2);

  PoseResult r;
  r.pose << R1p2 + t1.head<3>(), out.angles.roll, out.angles.pitch, out.angles.yaw;
  r.cos_pitch = std::min(out.cos_pitch, 1.0);  // a distance to lock: |n3| can round past 1
  r.status = out.cos_pitch > 0 ? Status::ok : Status::singular;
  if (J1 == nullptr && J2 == nullptr) return r;

  const double inv_c3 = r.status == Status::ok ? 1 / out.cos_pitch : std::numeric_limits<double>::quiet_NaN();
  const double c3 = out.pitch.c, s3 = out.pitch.s;
  if (J1 != nullptr) {
    Jacobian& J = *J1;
    const SinCos pitch1 = a1.pitch;
    const double C1 = out.yaw_from_yaw1.c, S1 = out.yaw_from_yaw1.s;
    J.setZero();
    J.block<3, 3>(0, 0).setIdentity();
    J.block<3, 3>(0, 3) = -skew(R1p2) * euler_rates_to_space_velocity(pitch1, a1.yaw);
    J.block<3, 3>(3, 3) << pitch1.c * C1 * inv_c3, S1 * inv_c3, 0,  //
        -pitch1.c * S1, C1, 0,                                      //
        (s3 * pitch1.c * C1 - c3 * pitch1.s) * inv_c3, s3 * S1 * inv_c3, c3 * inv_c3;
  }
  if (J2 != nullptr) {
    Jacobian& J = *J2;
    const SinCos pitch2 = a2.pitch;
    const double C2 = out.roll_from_roll2.c, S2 = out.roll_from_roll2.s;
    J.setZero();
    J.block<3, 3>(0, 0) = R1;
    J.block<3, 3>(3, 3) << c3 * inv_c3, s3 * S2 * inv_c3, (s3 * pitch2.c * C2 - c3 * pitch2.s) * inv_c3,  //
        0, C2, -pitch2.c * S2,                                                                          //
        0, S2 * inv_c3, pitch2.c * C2 * inv_c3;
  }
  return r;
}

// cos and sin of a - b from those of a and b.
inline SinCos sin_cos_of_difference(SinCos a, SinCos b) { return {a.s * b.c - a.c * b.s, a.c * b.c + a.s * b.s}; }

// The plain output: the angles of R3 (euler.hpp), J's sines and cosines those
// of the rounded angles.  Next to the output's lock R3's vanishing entries
// carry absolute errors ~u, so roll3 and yaw3 are off by ~u / c3, and so is
// cos(fl(theta3)) relative to c3.
inline ComposeOutput plain_compose_output(const Pose&, const Pose&, const Rotation& R3, const AngleSinCos& a1,
                                          const AngleSinCos& a2) {
  const Matrix3<double> R = to_array(R3);
  const EulerAngles<double> a = euler_from_rotation(R);
  return {a, sin_cos(a.pitch), sin_cos_of_difference(sin_cos(a.yaw), a1.yaw),
          sin_cos_of_difference(sin_cos(a.roll), a2.roll), cos_pitch_of(R)};
}

}  // namespace ominus
