// R3 = R1 R2's entries that decide the output angles, in 113-bit floating
// point (libquadmath, private to this library): the definitions of euler.hpp
// on boost's float128, from sincosq of the input angles, rounded once to
// double.  (sincosq is ~1 us, half of a separate sinq and cosq; the six of
// them are most of this function's cost.)
#include <quadmath.h>

#include <boost/multiprecision/float128.hpp>

#include "ominus/compose_lock.hpp"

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
}  // namespace

OutputEntries extended_output_entries(const Pose& t1, const Pose& t2) {
  const SinCosQ roll1 = sin_cos_q(t1[kRoll]), pitch1 = sin_cos_q(t1[kPitch]), yaw1 = sin_cos_q(t1[kYaw]);
  const SinCosQ roll2 = sin_cos_q(t2[kRoll]), pitch2 = sin_cos_q(t2[kPitch]), yaw2 = sin_cos_q(t2[kYaw]);
  const Matrix3<Q> R1 = rotation_from_sines_cosines(roll1.s, roll1.c, pitch1.s, pitch1.c, yaw1.s, yaw1.c);
  const Matrix3<Q> R2 = rotation_from_sines_cosines(roll2.s, roll2.c, pitch2.s, pitch2.c, yaw2.s, yaw2.c);
  // Only n3 = R1 n2 and the third row of R1 times o2, a2.
  const auto entry = [&](std::size_t i, std::size_t j) {
    return R1[i][0] * R2[0][j] + R1[i][1] * R2[1][j] + R1[i][2] * R2[2][j];
  };
  return output_entries_of(entry(0, 0), entry(1, 0), entry(2, 0), entry(2, 1), entry(2, 2), yaw1.s, yaw1.c, roll2.s,
                           roll2.c);
}

}  // namespace ominus
