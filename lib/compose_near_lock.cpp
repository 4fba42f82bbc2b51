// R3 = R1 R2's entries that decide the output angles, evaluated again from
// the input angles in more than double precision (compose_near_lock.hpp): the
// definitions of euler.hpp on double-double where its ~2^-72 absolute error
// is enough, on 113-bit floating point (libquadmath, private to this
// library) closer to the lock and for angles beyond the double-double table.
// The entries are rounded once to double.  (sincosq is most of the 113-bit
// path's cost, far above double-double's: hence double-double first.)
#include <quadmath.h>

#include <boost/multiprecision/float128.hpp>
#include <cmath>

#include "ominus/compose_near_lock.hpp"
#include "ominus/double_double.hpp"

namespace ominus::detail {
namespace {

using Q = boost::multiprecision::float128;

struct SinCosQ {
  Q s, c;
};
SinCosQ sin_cos_q(double angle) {
  __float128 s, c;
  sincosq(angle, &s, &c);
  return {Q(s), Q(c)};
}

// The entries, with what cancels next to the output's lock in the precision
// of sin_cos_of's results.  R3 = Rz(yaw1) M Rx(roll2) with
// M = Ry(pitch1) Rx(roll1) Rz(yaw2) Ry(pitch2), and the rotations by yaw1 and
// roll2 keep the lengths that vanish at lock: with m = M e_x and q = e_z^T M,
//   n3 = Rz(yaw1) m,   (n3z, o3z, a3z) = q Rx(roll2),   c3 = |(m_x, m_y)| = |(q_y, q_z)|,
//   yaw3 - yaw1 = atan2(m_y, m_x),   roll3 - roll2 = atan2(q_y, q_z).
// So only M takes the extended sines and cosines (of four angles, not six);
// m and q are rounded once, and the rotations by yaw1 and roll2 are done in
// double with their double sines and cosines: absolute errors ~u c3 in n3x,
// n3y, o3z, a3z, which move yaw3 and roll3 by ~u.
template <class SinCosOf>
OutputEntries output_entries_from_angles(const EulerAngles<double>& t1, const EulerAngles<double>& t2, SinCos yaw1,
                                         SinCos roll2, SinCosOf sin_cos_of) {
  const auto r1 = sin_cos_of(t1.roll), p1 = sin_cos_of(t1.pitch);
  const auto y2 = sin_cos_of(t2.yaw), p2 = sin_cos_of(t2.pitch);
  const auto d = [](const auto& x) { return static_cast<double>(x); };
  // m = Ry(pitch1) Rx(roll1) n2, n2 = Rz(yaw2) Ry(pitch2) e_x.
  const auto n2x = y2.c * p2.c, n2y = y2.s * p2.c, n2z = -p2.s;
  const auto vy = r1.c * n2y - r1.s * n2z, vz = r1.s * n2y + r1.c * n2z;
  const double mx = d(p1.c * n2x + p1.s * vz), my = d(vy), mz = d(p1.c * vz - p1.s * n2x);
  // q = (e_z^T Ry(pitch1) Rx(roll1)) Rz(yaw2) Ry(pitch2); its x entry is m_z.
  const auto a = -p1.s, b = p1.c * r1.s, c = p1.c * r1.c;
  const auto ay = a * y2.c + b * y2.s;
  const double qy = d(b * y2.c - a * y2.s), qz = d(ay * p2.s + c * p2.c);
  const double c3 = std::sqrt(mx * mx + my * my), c_roll = std::sqrt(qy * qy + qz * qz);
  return {yaw1.c * mx - yaw1.s * my,
          yaw1.s * mx + yaw1.c * my,
          mz,
          qy * roll2.c + qz * roll2.s,
          qz * roll2.c - qy * roll2.s,
          c3,
          {my / c3, mx / c3},
          {qy / c_roll, qz / c_roll}};
}

bool in_double_double_range(double angle) { return std::abs(angle) <= kDoubleDoubleSinCosRange; }

}  // namespace

OutputEntries extended_output_entries(const EulerAngles<double>& t1, const EulerAngles<double>& t2, SinCos yaw1,
                                      SinCos roll2) {
  if (in_double_double_range(t1.roll) && in_double_double_range(t1.pitch) && in_double_double_range(t2.yaw) &&
      in_double_double_range(t2.pitch)) {
    const OutputEntries e = output_entries_from_angles(t1, t2, yaw1, roll2, double_double_sin_cos);
    if (e.cos_pitch >= kComposeQuadBelowCosPitch) return e;
  }
  return output_entries_from_angles(t1, t2, yaw1, roll2, sin_cos_q);
}

}  // namespace ominus::detail
