// urdfdom_headers' conventions, checked numerically: Rotation::setFromRPY(roll,
// pitch, yaw) is the quaternion of R = Rz(yaw) Ry(pitch) Rx(roll), Rotation *
// Vector3 rotates by it, and getRPY returns the angles in that same order.
#include <urdf_model/pose.h>

#include "conventions_test_support.hpp"
#include "ominus/rotation.hpp"

using ominus::detail::rotation_of;

namespace ominus::peer {
namespace {

TEST(UrdfConventions, SetFromRpyIsRzRyRxAndGetRpyReturnsItsAngles) {
  for (const Pose& t : generic_test_poses()) {
    urdf::Rotation q;
    q.setFromRPY(t[kRoll], t[kPitch], t[kYaw]);
    // Column j of R is the rotated unit vector e_j.
    Rotation M;
    for (int j = 0; j < 3; ++j) {
      const urdf::Vector3 c = q * urdf::Vector3(j == 0, j == 1, j == 2);
      M.col(j) << c.x, c.y, c.z;
    }
    EXPECT_LE((M - rotation_of(t)).norm(), 16 * kU) << t.transpose();
    double roll = 0, pitch = 0, yaw = 0;
    q.getRPY(roll, pitch, yaw);
    EXPECT_NEAR(roll, t[kRoll], 16 * kU);
    EXPECT_NEAR(pitch, t[kPitch], 16 * kU);
    EXPECT_NEAR(yaw, t[kYaw], 16 * kU);
  }
}

}  // namespace
}  // namespace ominus::peer
