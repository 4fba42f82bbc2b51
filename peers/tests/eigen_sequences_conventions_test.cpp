// Eigen in its own sequences, checked numerically: AngleAxis products and
// eulerAngles(a0, a1, a2) are intrinsic 'A0 A1 A2' with the first angle in
// [0, pi]; EulerAngles<double, EulerSystemABC>(alpha, beta, gamma) is
// R_A(alpha) R_B(beta) R_C(gamma), intrinsic 'ABC' (not extrinsic, whatever
// "fixed axes" in its documentation suggests), for each of the 12 systems;
// and every Eigen peer in a sequence declares the one it computes in.
#include <Eigen/Geometry>
#include <numbers>
#include <unsupported/Eigen/EulerAngles>

#include "sequence_conventions_support.hpp"

namespace ominus::peer {
namespace {

template <class System>
double system_distance_to(Sequence sequence, const Pose& t) {
  const Rotation R = Eigen::EulerAngles<double, System>(t[kRoll], t[kPitch], t[kYaw]).toRotationMatrix();
  return (R - rotation_in(t, sequence)).norm();
}

// The rotation of EulerSystemABC is that of intrinsic 'ABC', and not that of extrinsic 'abc'.
template <class System>
void expect_system_is_intrinsic(Axis a, Axis b, Axis c) {
  const Sequence intrinsic{{a, b, c}, true};
  for (const Pose& t : generic_test_poses()) {
    EXPECT_LE(system_distance_to<System>(intrinsic, t), 16 * kU) << name_of(intrinsic) << " at " << t.transpose();
    EXPECT_GT(system_distance_to<System>(flipped(intrinsic), t), 1e-3) << name_of(intrinsic);
  }
}

TEST(EigenSequenceConventions, EveryEulerSystemIsIntrinsicInItsOrder) {
  using enum Axis;
  expect_system_is_intrinsic<Eigen::EulerSystemXYZ>(x, y, z);
  expect_system_is_intrinsic<Eigen::EulerSystemXZY>(x, z, y);
  expect_system_is_intrinsic<Eigen::EulerSystemYXZ>(y, x, z);
  expect_system_is_intrinsic<Eigen::EulerSystemYZX>(y, z, x);
  expect_system_is_intrinsic<Eigen::EulerSystemZXY>(z, x, y);
  expect_system_is_intrinsic<Eigen::EulerSystemZYX>(z, y, x);
  expect_system_is_intrinsic<Eigen::EulerSystemXYX>(x, y, x);
  expect_system_is_intrinsic<Eigen::EulerSystemXZX>(x, z, x);
  expect_system_is_intrinsic<Eigen::EulerSystemYXY>(y, x, y);
  expect_system_is_intrinsic<Eigen::EulerSystemYZY>(y, z, y);
  expect_system_is_intrinsic<Eigen::EulerSystemZXZ>(z, x, z);
  expect_system_is_intrinsic<Eigen::EulerSystemZYZ>(z, y, z);
}

// eulerAngles(a0, a1, a2) of R_a0(a1) R_a1(a2) R_a2(a3) gives back that rotation, its first angle in [0, pi].
TEST(EigenSequenceConventions, EulerAnglesIsIntrinsicWithTheFirstAngleInZeroPi) {
  for (const Sequence& s : kAllSequences) {
    if (!s.intrinsic) continue;
    const auto index = [](Axis a) { return static_cast<Eigen::Index>(a); };
    for (const Pose& t : generic_test_poses()) {
      const Rotation R = rotation_in(t, s);
      const Eigen::Vector3d a = R.eulerAngles(index(s.axes[0]), index(s.axes[1]), index(s.axes[2]));
      EXPECT_GE(a[0], 0) << name_of(s);
      EXPECT_LE(a[0], std::numbers::pi) << name_of(s);
      Pose back = t;
      back.tail<3>() = a;
      EXPECT_LE((rotation_in(back, s) - R).norm(), 16 * kU) << name_of(s) << " at " << t.transpose();
    }
  }
}

TEST(EigenSequenceConventions, EveryPeerInASequenceDeclaresIt) {
  int checked = 0;
  for (const Implementation* peer : all_peers()) {
    const std::string name(peer->name);
    if (!name.starts_with("eigen_euler_angles_") && !name.starts_with("eigen_euler_system_")) continue;
    ++checked;
    EXPECT_EQ(name.substr(name.size() - 3), name_of(peer->sequence)) << name;
    expect_declared_sequence_holds(*peer, flipped(peer->sequence));
    expect_declared_sequence_holds(*peer, reversed(peer->sequence.proper() ? flipped(peer->sequence) : peer->sequence));
  }
  EXPECT_EQ(checked, 22);  // 11 axis triples each (all 12 but ZYX, judged in 'xyz')
}

}  // namespace
}  // namespace ominus::peer
