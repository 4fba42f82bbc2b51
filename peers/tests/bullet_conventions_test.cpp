// Bullet's conventions (double build), checked numerically:
// btMatrix3x3::setEulerZYX(roll, pitch, yaw) is R = Rz(yaw) Ry(pitch)
// Rx(roll), and both getEulerZYX and getEulerYPR return (yaw about z, pitch
// about y, roll about x) of that product, whatever getEulerYPR's comment says
// (yaw about y, pitch about x, roll about z).
#include <LinearMath/btMatrix3x3.h>

#include "conventions_test_support.hpp"
#include "ominus/rotation.hpp"

using ominus::detail::rotation_of;

namespace ominus::peer {
namespace {

static_assert(sizeof(btScalar) == sizeof(double));

btMatrix3x3 bullet_rotation(const Pose& t) {
  btMatrix3x3 R;
  R.setEulerZYX(t[kRoll], t[kPitch], t[kYaw]);
  return R;
}

TEST(BulletConventions, SetEulerZyxTakesRollPitchYawOfRzRyRx) {
  for (const Pose& t : generic_test_poses()) {
    const btMatrix3x3 R = bullet_rotation(t);
    Rotation M;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) M(i, j) = R[i][j];
    EXPECT_LE((M - rotation_of(t)).norm(), 8 * kU) << t.transpose();
  }
}

TEST(BulletConventions, GetEulerZyxAndGetEulerYprReturnYawPitchRollAboutZYX) {
  for (const Pose& t : generic_test_poses()) {
    const btMatrix3x3 R = bullet_rotation(t);
    btScalar yaw = 0, pitch = 0, roll = 0;
    R.getEulerZYX(yaw, pitch, roll);
    EXPECT_NEAR(roll, t[kRoll], 8 * kU);
    EXPECT_NEAR(pitch, t[kPitch], 8 * kU);
    EXPECT_NEAR(yaw, t[kYaw], 8 * kU);
    R.getEulerYPR(yaw, pitch, roll);
    EXPECT_NEAR(roll, t[kRoll], 8 * kU);
    EXPECT_NEAR(pitch, t[kPitch], 8 * kU);
    EXPECT_NEAR(yaw, t[kYaw], 8 * kU);
  }
}

}  // namespace
}  // namespace ominus::peer
