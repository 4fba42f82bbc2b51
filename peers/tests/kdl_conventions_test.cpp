// KDL's conventions, checked numerically: Rotation::RPY(roll, pitch, yaw) is
// about the fixed x, y, z axes, R = Rz(yaw) Ry(pitch) Rx(roll), and GetRPY
// returns the angles in that same order.
#include <kdl/frames.hpp>

#include "conventions_test_support.hpp"
#include "ominus/rotation.hpp"

using ominus::detail::rotation_of;

namespace ominus::peer {
namespace {

TEST(KdlConventions, RpyIsAboutFixedXYZAndGetRpyReturnsItsAngles) {
  for (const Pose& t : generic_test_poses()) {
    const KDL::Rotation R = KDL::Rotation::RPY(t[kRoll], t[kPitch], t[kYaw]);
    Rotation M;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) M(i, j) = R(i, j);
    EXPECT_LE((M - rotation_of(t)).norm(), 8 * kU) << t.transpose();
    double roll = 0, pitch = 0, yaw = 0;
    R.GetRPY(roll, pitch, yaw);
    EXPECT_NEAR(roll, t[kRoll], 8 * kU);
    EXPECT_NEAR(pitch, t[kPitch], 8 * kU);
    EXPECT_NEAR(yaw, t[kYaw], 8 * kU);
  }
}

}  // namespace
}  // namespace ominus::peer
