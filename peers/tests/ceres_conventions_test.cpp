// Ceres's conventions, checked numerically: EulerAnglesToRotationMatrix takes
// degrees, its {pitch, roll, yaw} = euler[0..2] rotate about x, y, z, and
// R = Rz Ry Rx: our roll, pitch, yaw in that order.  Both Jet peers'
// Jacobians are the oracle's at generic poses.
#include <ceres/rotation.h>

#include <numbers>

#include "conventions_test_support.hpp"
#include "ominus/rotation.hpp"

using ominus::detail::rotation_distance;
using ominus::detail::rotation_of;

namespace ominus::peer {
namespace {

TEST(CeresConventions, EulerAnglesInDegreesAboutXYZBuildRzRyRx) {
  for (const Pose& t : generic_test_poses()) {
    const double degrees[3] = {t[kRoll] * 180 / std::numbers::pi, t[kPitch] * 180 / std::numbers::pi,
                               t[kYaw] * 180 / std::numbers::pi};
    double R_row_major[9];
    ceres::EulerAnglesToRotationMatrix(degrees, 3, R_row_major);
    const Rotation R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(R_row_major);
    EXPECT_LE((R - rotation_of(t)).norm(), 16 * kU) << t.transpose();
  }
}

TEST(CeresConventions, BothJetPeersInvertLikeTheOracle) {
  for (const Pose& t : generic_test_poses()) {
    const oracle::Inverse exact = oracle::inverse(t);
    for (const char* name : {"ceres_jet_value", "ceres_rotation"}) {
      const Pose inverse = peer_named(name).inverse(t, nullptr).pose;
      EXPECT_LE(rotation_distance(rotation_of(inverse), rotation_of(exact.pose)), 1e-14) << name << t.transpose();
      EXPECT_LE((inverse.head<3>() - exact.pose.head<3>()).norm(), 1e-13 * (1 + t.head<3>().norm())) << name;
    }
  }
}

TEST(CeresConventions, JetJacobiansAreTheOracles) {
  for (const Pose& t : generic_test_poses()) {
    EXPECT_LE(jacobian_distance_to_oracle(peer_named("ceres_jet_value"), t), 1e-13) << t.transpose();
    EXPECT_LE(jacobian_distance_to_oracle(peer_named("ceres_rotation"), t), 1e-13) << t.transpose();
  }
}

}  // namespace
}  // namespace ominus::peer
