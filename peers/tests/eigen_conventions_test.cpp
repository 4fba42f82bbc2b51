// Eigen's conventions, checked numerically: eulerAngles(2, 1, 0) returns
// [yaw, pitch, roll] of R = AngleAxis(yaw, z) AngleAxis(pitch, y)
// AngleAxis(roll, x) with yaw in [0, pi] (the other solution where our yaw is
// negative); EulerAngles<double, EulerSystemZYX>(yaw, pitch, roll) is that
// same product, and its angles from a matrix are ours, in our ranges.
#include <Eigen/Geometry>
#include <numbers>
#include <unsupported/Eigen/EulerAngles>

#include "conventions_test_support.hpp"
#include "ominus/rotation.hpp"

using ominus::detail::rotation_of;

namespace ominus::peer {
namespace {

using std::numbers::pi;

TEST(EigenConventions, EulerAnglesIsYawPitchRollOfRzRyRxWithYawInZeroPi) {
  int other_solution = 0;
  for (const Pose& t : generic_test_poses()) {
    const Rotation R = rotation_of(t);
    const Eigen::Vector3d ypr = R.eulerAngles(2, 1, 0);
    EXPECT_GE(ypr[0], 0);
    EXPECT_LE(ypr[0], pi);
    const Rotation back =
        (Eigen::AngleAxisd(ypr[0], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(ypr[1], Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(ypr[2], Eigen::Vector3d::UnitX()))
            .toRotationMatrix();
    EXPECT_LE((back - R).norm(), 16 * kU) << t.transpose();
    if (t[kYaw] >= 0) {
      EXPECT_NEAR(ypr[0], t[kYaw], 8 * kU);
      EXPECT_NEAR(ypr[1], t[kPitch], 8 * kU);
      EXPECT_NEAR(ypr[2], t[kRoll], 8 * kU);
    } else {  // (yaw + pi, pi - pitch, roll + pi), the angles each up to 2 pi
      ++other_solution;
      EXPECT_NEAR(std::remainder(ypr[0] - (t[kYaw] + pi), 2 * pi), 0, 8 * kU);
      EXPECT_NEAR(std::remainder(ypr[1] - (pi - t[kPitch]), 2 * pi), 0, 8 * kU);
      EXPECT_NEAR(std::remainder(ypr[2] - (t[kRoll] + pi), 2 * pi), 0, 8 * kU);
    }
  }
  EXPECT_GT(other_solution, 0);  // the test poses include negative yaws
}

TEST(EigenConventions, EulerSystemZyxIsRzRyRxAndReturnsOurAngles) {
  for (const Pose& t : generic_test_poses()) {
    const Eigen::EulerAnglesZYXd angles(t[kYaw], t[kPitch], t[kRoll]);
    EXPECT_LE((angles.toRotationMatrix() - rotation_of(t)).norm(), 8 * kU) << t.transpose();
    const Eigen::EulerAnglesZYXd back(rotation_of(t));
    EXPECT_NEAR(back.alpha(), t[kYaw], 8 * kU);
    EXPECT_NEAR(back.beta(), t[kPitch], 8 * kU);
    EXPECT_NEAR(back.gamma(), t[kRoll], 8 * kU);
  }
}

}  // namespace
}  // namespace ominus::peer
