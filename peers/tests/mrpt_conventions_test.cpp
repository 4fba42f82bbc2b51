// MRPT's conventions, checked numerically: CPose3D(x, y, z, yaw, pitch, roll)
// builds R = Rz(yaw) Ry(pitch) Rx(roll), its getters return the angles it was
// given, and CPose3DPDFGaussian's covariance is in the order x y z yaw pitch
// roll (the Jacobian recovered through it, reordered, is the oracle's).
#include <mrpt/poses/CPose3D.h>

#include "conventions_test_support.hpp"
#include "mrpt_order.hpp"
#include "ominus/rotation.hpp"

using ominus::detail::rotation_distance;
using ominus::detail::rotation_of;

namespace ominus::peer {
namespace {

TEST(MrptConventions, CPose3DTakesYawPitchRollAndBuildsRzRyRx) {
  for (const Pose& t : generic_test_poses()) {
    const mrpt::poses::CPose3D pose = to_mrpt(t);
    const Rotation R = pose.getRotationMatrix().asEigen();
    EXPECT_LE((R - rotation_of(t)).norm(), 8 * kU) << t.transpose();
    EXPECT_NEAR(pose.yaw(), t[kYaw], 8 * kU);
    EXPECT_NEAR(pose.pitch(), t[kPitch], 8 * kU);
    EXPECT_NEAR(pose.roll(), t[kRoll], 8 * kU);
    EXPECT_EQ(from_mrpt(pose).head<3>(), t.head<3>());
  }
}

TEST(MrptConventions, CPose3DInverseIsOurInverse) {
  for (const Pose& t : generic_test_poses()) {
    const oracle::Inverse exact = oracle::inverse(t);
    Jacobian unused;
    const Pose inverse = peer_named("mrpt_cpose3d").inverse(t, &unused).pose;
    EXPECT_LE(rotation_distance(rotation_of(inverse), rotation_of(exact.pose)), 1e-14) << t.transpose();
    EXPECT_LE((inverse.head<3>() - exact.pose.head<3>()).norm(), 1e-13 * (1 + t.head<3>().norm()));
  }
}

// Up to the sign of the angle rows: at some poses MRPT's covariance has the
// translation-rotation block with the wrong sign (a finding, reports/peers.md);
// a wrong order of the angles would show in every entry of the angle rows.
TEST(MrptConventions, GaussianCovarianceIsInYawPitchRollOrder) {
  for (const Pose& t : generic_test_poses()) {
    Jacobian J;
    peer_named("mrpt_pdf_gaussian").inverse(t, &J);
    const Jacobian exact = oracle::inverse(t).J_inv_t;
    Jacobian angle_rows_flipped = J;
    angle_rows_flipped.bottomRows<3>() *= -1;
    const double distance = std::min((J - exact).norm(), (angle_rows_flipped - exact).norm()) / exact.norm();
    EXPECT_LE(distance, 1e-12) << t.transpose();
  }
}

}  // namespace
}  // namespace ominus::peer
