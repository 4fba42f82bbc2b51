// R3 = R1 R2's entries that decide the output angles, evaluated again from
// the input angles in more than double precision (compose_lock.hpp): the
// definitions of euler.hpp on double-double where its ~2^-72 absolute error
// is enough, on 113-bit floating point (libquadmath, private to this
// library) closer to the lock and for angles beyond the double-double table.
// The entries are rounded once to double.  (sincosq is ~1 us; the six of them
// are most of the 113-bit path's cost, ~8 us against ~0.3 us in double-double.)
#include <quadmath.h>

#include <boost/multiprecision/float128.hpp>
#include <cmath>

#include "ominus/compose_lock.hpp"
#include "ominus/double_double.hpp"

namespace ominus {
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

// The entries in the precision of sin_cos_of's results.
template <class SinCosOf>
OutputEntries output_entries_from_angles(const EulerAngles<double>& t1, const EulerAngles<double>& t2,
                                         SinCosOf sin_cos_of) {
  const auto roll1 = sin_cos_of(t1.roll), pitch1 = sin_cos_of(t1.pitch), yaw1 = sin_cos_of(t1.yaw);
  const auto roll2 = sin_cos_of(t2.roll), pitch2 = sin_cos_of(t2.pitch), yaw2 = sin_cos_of(t2.yaw);
  const auto R1 = rotation_from_sines_cosines(roll1.s, roll1.c, pitch1.s, pitch1.c, yaw1.s, yaw1.c);
  const auto R2 = rotation_from_sines_cosines(roll2.s, roll2.c, pitch2.s, pitch2.c, yaw2.s, yaw2.c);
  // Only n3 = R1 n2 and the third row of R1 times o2, a2.
  const auto entry = [&](std::size_t i, std::size_t j) {
    return R1[i][0] * R2[0][j] + R1[i][1] * R2[1][j] + R1[i][2] * R2[2][j];
  };
  return output_entries_of(entry(0, 0), entry(1, 0), entry(2, 0), entry(2, 1), entry(2, 2), yaw1.s, yaw1.c, roll2.s,
                           roll2.c);
}

bool in_double_double_range(const EulerAngles<double>& a) {
  const auto in = [](double angle) { return std::abs(angle) <= kDoubleDoubleSinCosRange; };
  return in(a.roll) && in(a.pitch) && in(a.yaw);
}

}  // namespace

OutputEntries extended_output_entries(const EulerAngles<double>& t1, const EulerAngles<double>& t2) {
  if (in_double_double_range(t1) && in_double_double_range(t2)) {
    const OutputEntries e = output_entries_from_angles(t1, t2, double_double_sin_cos);
    if (e.cos_pitch >= kComposeQuadBelowCosPitch) return e;
  }
  return output_entries_from_angles(t1, t2, sin_cos_q);
}

}  // namespace ominus
