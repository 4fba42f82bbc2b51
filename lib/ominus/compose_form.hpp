// The closed form of t1 (+) t2 = (R1 p2 + p1, angles of R1 R2) and its
// Jacobians J1 = d/dt1, J2 = d/dt2, shared by every implementation of (+),
// written once for S = double and for vectors of lanes (simd_compose_kernel.hpp).
// Implementations differ only in how they take the output angles from
// R3 = R1 R2 and the sines and cosines J's angle rows need (the `Output`).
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

#include <limits>

#include "ominus/angular_rates.hpp"
#include "ominus/euler.hpp"
#include "ominus/lanes.hpp"
#include "ominus/nonfinite.hpp"
#include "ominus/pose.hpp"
#include "ominus/rotation.hpp"
#include "ominus/transcendentals.hpp"

namespace ominus::detail {

// The output angles, and what J's angle rows need of them: sin and cos of
// pitch3 (cos_pitch = c3 >= 0, 0 at the output's lock: status singular, no J
// rows), and cos and sin of yaw3 - yaw1 and of roll3 - roll2.
template <class S>
struct ComposeOutputOf {
  EulerAngles<S> angles;
  SinCosOf<S> pitch;
  SinCosOf<S> yaw_from_yaw1, roll_from_roll2;  // {S1, C1}, {S2, C2}
  S cos_pitch;
};
using ComposeOutput = ComposeOutputOf<double>;

// The sines and cosines of a pose's three angles, each taken once.
template <class S>
struct AngleSinCosOf {
  SinCosOf<S> roll, pitch, yaw;
};
using AngleSinCos = AngleSinCosOf<double>;

// Math: how the sines and cosines are taken (transcendentals.hpp), three at a
// time; P: a Pose or a PoseOf<S> (angles at 3, 4, 5).
template <class Math = OneAtATime, class P>
auto sin_cos_of_angles(const P& t) {
  const auto [roll, pitch, yaw] = Math::sin_cos_of(t[kRoll], t[kPitch], t[kYaw]);
  return AngleSinCosOf<std::decay_t<decltype(roll.s)>>{roll, pitch, yaw};
}
template <class S>
Matrix3<S> rotation_of(const AngleSinCosOf<S>& a) {
  return rotation_from_sines_cosines(a.roll.s, a.roll.c, a.pitch.s, a.pitch.c, a.yaw.s, a.yaw.c);
}

// What the output and both Jacobians are taken from: the inputs' sines and
// cosines, R1, R1 p2 and R3 = R1 R2 (plain products in S; what a caller does
// not use of R3 is never computed once inlined).
template <class S>
struct ComposeProductsOf {
  AngleSinCosOf<S> a1, a2;
  Matrix3<S> R1, R3;
  Vector3<S> R1p2;
};
using ComposeProducts = ComposeProductsOf<double>;

template <class Math = OneAtATime, class P>
auto compose_products(const P& t1, const P& t2) {
  const auto a1 = sin_cos_of_angles<Math>(t1), a2 = sin_cos_of_angles<Math>(t2);
  using S = std::decay_t<decltype(a1.roll.s)>;
  const Matrix3<S> R1 = rotation_of(a1);
  return ComposeProductsOf<S>{a1, a2, R1, multiply(R1, rotation_of(a2)),
                              multiply(R1, Vector3<S>{t2[kX], t2[kY], t2[kZ]})};
}

// The distance to lock the result reports: |n3| can round past 1.
template <class S>
S reported_cos_pitch(const S& c3) {
  return select(S(1.0) < c3, S(1.0), c3);
}

// 1 / c3, NaN at the output's lock (where J's angle rows do not exist).
template <class S>
S inverse_cos_pitch(const S& c3) {
  return select(c3 > 0.0, 1 / c3, S(std::numeric_limits<double>::quiet_NaN()));
}

// J1's 36 entries to put(row, column, value), each once, as inverse_jacobian does.
template <class S, class Put>
void compose_jacobian_1(const ComposeProductsOf<S>& f, const ComposeOutputOf<S>& out, Put&& put) {
  const S zero(0.0), one(1.0);
  const S inv_c3 = inverse_cos_pitch(out.cos_pitch);
  const S c3 = out.pitch.c, s3 = out.pitch.s, c1 = f.a1.pitch.c, s1 = f.a1.pitch.s;
  const S C1 = out.yaw_from_yaw1.c, S1 = out.yaw_from_yaw1.s;
  for (int row = 0; row < 3; ++row)
    for (int column = 0; column < 3; ++column) put(row, column, row == column ? one : zero);
  // -[v]x E_s(a1), v = R1 p2: E_s's first column is R1's n1, its second
  // (-sin yaw1, cos yaw1, 0), its third e_z.
  const Vector3<S>& v = f.R1p2;
  const S n1x = f.R1[0][0], n1y = f.R1[1][0], n1z = f.R1[2][0], sy = f.a1.yaw.s, cy = f.a1.yaw.c;
  put(0, 3, v[2] * n1y - v[1] * n1z), put(0, 4, v[2] * cy), put(0, 5, -v[1]);
  put(1, 3, v[0] * n1z - v[2] * n1x), put(1, 4, v[2] * sy), put(1, 5, v[0]);
  put(2, 3, v[1] * n1x - v[0] * n1y), put(2, 4, -(v[1] * sy) - v[0] * cy), put(2, 5, zero);
  for (int row = 3; row < 6; ++row)
    for (int column = 0; column < 3; ++column) put(row, column, zero);
  put(3, 3, c1 * C1 * inv_c3), put(3, 4, S1 * inv_c3), put(3, 5, zero);
  put(4, 3, -c1 * S1), put(4, 4, C1), put(4, 5, zero);
  put(5, 3, (s3 * c1 * C1 - c3 * s1) * inv_c3), put(5, 4, s3 * S1 * inv_c3), put(5, 5, c3 * inv_c3);
}

// J2's 36 entries.
template <class S, class Put>
void compose_jacobian_2(const ComposeProductsOf<S>& f, const ComposeOutputOf<S>& out, Put&& put) {
  const S zero(0.0);
  const S inv_c3 = inverse_cos_pitch(out.cos_pitch);
  const S c3 = out.pitch.c, s3 = out.pitch.s, c2 = f.a2.pitch.c, s2 = f.a2.pitch.s;
  const S C2 = out.roll_from_roll2.c, S2 = out.roll_from_roll2.s;
  for (int row = 0; row < 3; ++row) {
    for (int column = 0; column < 3; ++column) put(row, column, f.R1[row][column]);
    for (int column = 3; column < 6; ++column) put(row, column, zero);
  }
  for (int row = 3; row < 6; ++row)
    for (int column = 0; column < 3; ++column) put(row, column, zero);
  put(3, 3, c3 * inv_c3), put(3, 4, s3 * S2 * inv_c3), put(3, 5, (s3 * c2 * C2 - c3 * s2) * inv_c3);
  put(4, 3, zero), put(4, 4, C2), put(4, 5, -c2 * S2);
  put(5, 3, zero), put(5, 4, S2 * inv_c3), put(5, 5, c2 * C2 * inv_c3);
}

// output(t1, t2, products) -> ComposeOutput; the sines and cosines taken
// through Math.  The scalar entry of every implementation of the closed form.
template <class Math = OneAtATime, class Output>
PoseResult compose_closed_form(const Pose& t1, const Pose& t2, Jacobian* J1, Jacobian* J2, Output&& output) {
  if (!all_finite(t1) || !all_finite(t2)) {
    if (J2 != nullptr) invalid_input_result(J2);
    return invalid_input_result(J1);
  }
  const ComposeProducts f = compose_products<Math>(t1, t2);
  const ComposeOutput out = output(t1, t2, f);

  PoseResult r;
  r.pose << f.R1p2[0] + t1[kX], f.R1p2[1] + t1[kY], f.R1p2[2] + t1[kZ], out.angles.roll, out.angles.pitch,
      out.angles.yaw;
  r.cos_pitch = reported_cos_pitch(out.cos_pitch);
  r.status = out.cos_pitch > 0 ? Status::ok : Status::singular;
  if (J1 != nullptr)
    compose_jacobian_1(f, out, [J1](int row, int column, double value) { (*J1)(row, column) = value; });
  if (J2 != nullptr)
    compose_jacobian_2(f, out, [J2](int row, int column, double value) { (*J2)(row, column) = value; });
  return r;
}

// compose_closed_form's steps for finite t1, t2, with J1's entries to the
// put(row, column, value) that sink(J1) returns where J1 is given, and J2's
// likewise: a sequence's one-pose entry stores them in its own slots
// (sequence_reduction.hpp's JacobianInSequence).  Not shared with
// compose_closed_form: routing analytic's own entry through it changes how
// the compiler schedules that entry, whose instructions are held fixed.
template <class Math = OneAtATime, class Output, class Sink>
PoseResult compose_closed_form_of(const Pose& t1, const Pose& t2, Jacobian* J1, Jacobian* J2, Output&& output,
                                  Sink&& sink) {
  const ComposeProducts f = compose_products<Math>(t1, t2);
  const ComposeOutput out = output(t1, t2, f);

  PoseResult r;
  r.pose << f.R1p2[0] + t1[kX], f.R1p2[1] + t1[kY], f.R1p2[2] + t1[kZ], out.angles.roll, out.angles.pitch,
      out.angles.yaw;
  r.cos_pitch = reported_cos_pitch(out.cos_pitch);
  r.status = out.cos_pitch > 0 ? Status::ok : Status::singular;
  if (J1 != nullptr) compose_jacobian_1(f, out, sink(J1));
  if (J2 != nullptr) compose_jacobian_2(f, out, sink(J2));
  return r;
}

// cos and sin of a - b from those of a and b.
inline SinCos sin_cos_of_difference(SinCos a, SinCos b) { return {a.s * b.c - a.c * b.s, a.c * b.c + a.s * b.s}; }

// The plain output: the angles of R3 (euler.hpp), J's sines and cosines those
// of the rounded angles.  Next to the output's lock R3's vanishing entries
// carry absolute errors ~u, so roll3 and yaw3 are off by ~u / c3, and so is
// cos(fl(theta3)) relative to c3.
inline ComposeOutput plain_compose_output(const Pose&, const Pose&, const ComposeProducts& f) {
  const EulerAngles<double> a = euler_from_rotation(f.R3);
  return {a, sin_cos(a.pitch), sin_cos_of_difference(sin_cos(a.yaw), f.a1.yaw),
          sin_cos_of_difference(sin_cos(a.roll), f.a2.roll), cos_pitch_of(f.R3)};
}

}  // namespace ominus::detail
