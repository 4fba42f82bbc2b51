// KDL's conventions, checked numerically: Rotation::RPY(roll, pitch, yaw) is
// about the fixed x, y, z axes, R = Rz(yaw) Ry(pitch) Rx(roll), and GetRPY
// returns the angles in that same order; EulerZYZ and EulerZYX are intrinsic
// 'ZYZ' and 'ZYX', and the peers of them declare so.
#include <kdl/frames.hpp>

#include "ominus/rotation.hpp"
#include "sequence_conventions_support.hpp"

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

namespace ominus::peer {
namespace {

Rotation matrix_of(const KDL::Rotation& R) {
  Rotation M;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) M(i, j) = R(i, j);
  return M;
}

// EulerZYZ(alpha, beta, gamma) = Rz(alpha) Ry(beta) Rz(gamma) about moving axes, intrinsic 'ZYZ'; GetEulerZYZ returns
// those angles where beta is in (0, pi).  EulerZYX is intrinsic 'ZYX', GetEulerZYX its angles.
TEST(KdlConventions, EulerZyzAndZyxAreIntrinsic) {
  for (const Pose& t : generic_test_poses()) {
    EXPECT_LE((matrix_of(KDL::Rotation::EulerZYZ(t[kRoll], t[kPitch], t[kYaw])) - rotation_in(t, kIntrinsicZyz)).norm(),
              8 * kU);
    EXPECT_LE((matrix_of(KDL::Rotation::EulerZYX(t[kRoll], t[kPitch], t[kYaw])) - rotation_in(t, kIntrinsicZyx)).norm(),
              8 * kU);
    Pose proper = t;
    proper[kPitch] = std::abs(t[kPitch]);  // beta in (0, pi)
    double a = 0, b = 0, c = 0;
    KDL::Rotation::EulerZYZ(proper[kRoll], proper[kPitch], proper[kYaw]).GetEulerZYZ(a, b, c);
    EXPECT_NEAR(a, proper[kRoll], 8 * kU);
    EXPECT_NEAR(b, proper[kPitch], 8 * kU);
    EXPECT_NEAR(c, proper[kYaw], 8 * kU);
    KDL::Rotation::EulerZYX(t[kRoll], t[kPitch], t[kYaw]).GetEulerZYX(a, b, c);
    EXPECT_NEAR(a, t[kRoll], 8 * kU);
    EXPECT_NEAR(b, t[kPitch], 8 * kU);
    EXPECT_NEAR(c, t[kYaw], 8 * kU);
  }
}

TEST(KdlConventions, EulerPeersDeclareTheirSequences) {
  EXPECT_EQ(peer_named("kdl_euler_zyz").sequence, kIntrinsicZyz);
  EXPECT_EQ(peer_named("kdl_euler_zyx").sequence, kIntrinsicZyx);
  expect_declared_sequence_holds(peer_named("kdl_euler_zyz"), flipped(kIntrinsicZyz));
  expect_declared_sequence_holds(peer_named("kdl_euler_zyx"), kXyz);  // the angles not reversed: wrong
  expect_declared_sequence_holds(peer_named("kdl_euler_zyx"), flipped(kIntrinsicZyx));
}

}  // namespace
}  // namespace ominus::peer
