// R3 = R1 R2's entries that decide the output angles, in 113-bit floating
// point (libquadmath, private to this library): the definitions of euler.hpp
// evaluated on boost's float128, rounded once to double.
#include <boost/multiprecision/float128.hpp>

#include "ominus/compose_lock.hpp"

namespace ominus {

OutputEntries extended_output_entries(const Pose& t1, const Pose& t2) {
  using Q = boost::multiprecision::float128;
  const Matrix3<Q> R1 = rotation_from_euler(Q(t1[kRoll]), Q(t1[kPitch]), Q(t1[kYaw]));
  const Matrix3<Q> R2 = rotation_from_euler(Q(t2[kRoll]), Q(t2[kPitch]), Q(t2[kYaw]));
  // Only n3 = R1 n2 and the third row of R1 times o2, a2.
  const auto entry = [&](std::size_t i, std::size_t j) {
    return R1[i][0] * R2[0][j] + R1[i][1] * R2[1][j] + R1[i][2] * R2[2][j];
  };
  using std::cos, std::sin;
  const Q yaw1(t1[kYaw]), roll2(t2[kRoll]);
  return output_entries_of(entry(0, 0), entry(1, 0), entry(2, 0), entry(2, 1), entry(2, 2), sin(yaw1), cos(yaw1),
                           sin(roll2), cos(roll2));
}

}  // namespace ominus
