// tf2's conventions, checked numerically: Matrix3x3::setRPY(roll, pitch, yaw)
// is about the fixed x, y, z axes, R = Rz(yaw) Ry(pitch) Rx(roll), and getRPY
// returns the angles in that same order; tf2Scalar is double.
#include <tf2/LinearMath/Matrix3x3.h>

#include <type_traits>

#include "conventions_test_support.hpp"
#include "ominus/rotation.hpp"

using ominus::detail::rotation_of;

namespace ominus::peer {
namespace {

static_assert(std::is_same_v<tf2Scalar, double>);

TEST(Tf2Conventions, SetRpyIsAboutFixedXYZAndGetRpyReturnsItsAngles) {
  for (const Pose& t : generic_test_poses()) {
    tf2::Matrix3x3 R;
    R.setRPY(t[kRoll], t[kPitch], t[kYaw]);
    Rotation M;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) M(i, j) = R[i][j];
    EXPECT_LE((M - rotation_of(t)).norm(), 8 * kU) << t.transpose();
    double roll = 0, pitch = 0, yaw = 0;
    R.getRPY(roll, pitch, yaw);
    EXPECT_NEAR(roll, t[kRoll], 8 * kU);
    EXPECT_NEAR(pitch, t[kPitch], 8 * kU);
    EXPECT_NEAR(yaw, t[kYaw], 8 * kU);
  }
}

}  // namespace
}  // namespace ominus::peer
