// The shared conventions (docs/design.md §1) and the singularity contract of the
// reference at the places a random generator never hits exactly.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "ominus/implementation.hpp"
#include "ominus/reference.hpp"
#include "ominus/rotation.hpp"

using namespace ominus::detail;  // lib's internals (lib/ominus/)

namespace ominus {
namespace {

constexpr double pi = std::numbers::pi;

Pose pose(double x, double y, double z, double roll, double pitch, double yaw) {
  Pose t;
  t << x, y, z, roll, pitch, yaw;
  return t;
}

TEST(Conventions, RotationIsYawPitchRollAboutFixedAxes) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> angle(-4, 4);
  for (int k = 0; k < 100; ++k) {
    const double roll = angle(random), pitch = angle(random), yaw = angle(random);
    const Rotation expected =
        (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
            .toRotationMatrix();
    EXPECT_LT((rotation_of(pose(0, 0, 0, roll, pitch, yaw)) - expected).norm(), 4e-15);  // a few ulps on 9 entries
  }
}

TEST(Conventions, AnglesAreCanonicalAndReproduceTheRotation) {
  std::mt19937_64 random(8);
  std::uniform_real_distribution<double> angle(-100, 100);
  for (int k = 0; k < 1000; ++k) {
    const Pose t = pose(0, 0, 0, angle(random), angle(random), angle(random));
    const EulerAngles<double> e = euler_from_rotation(to_array(rotation_of(t)));
    EXPECT_GT(e.roll, -pi);
    EXPECT_LE(e.roll, pi);
    EXPECT_GT(e.yaw, -pi);
    EXPECT_LE(e.yaw, pi);
    EXPECT_GE(e.pitch, -pi / 2);
    EXPECT_LE(e.pitch, pi / 2);
    EXPECT_LT(rotation_distance(rotation_of(pose(0, 0, 0, e.roll, e.pitch, e.yaw)), rotation_of(t)), 1e-12);
  }
}

TEST(Conventions, MinusPiBecomesPi) {
  EXPECT_EQ(canonical_angle(std::atan2(-0.0, -1.0)), pi);
  EXPECT_EQ(canonical_angle(-1.0), -1.0);
}

TEST(Conventions, RotationDistanceIsAccurateForTinyAngles) {
  const Rotation a = rotation_of(pose(0, 0, 0, 0, 0, 0));
  const Rotation b = rotation_of(pose(0, 0, 0, 1e-12, 0, 0));
  EXPECT_NEAR(rotation_distance(a, b), 1e-12, 1e-24);
}

// psi = phi = pi/2, theta = 0 (as doubles): a_x = sin(phi) sin(psi) rounds to
// 1, so the seed's 1 - a_x^2 is 0 and its Q cannot be evaluated.  (Exactly,
// cos(theta') = 8.7e-17 there: no double input reaches the lock itself.)
TEST(ReferenceContract, LockInDoublesIsSingularWithFinitePose) {
  Jacobian J;
  const PoseResult r = find_implementation("reference")->inverse(pose(1, 2, 3, pi / 2, 0, pi / 2), &J);
  EXPECT_EQ(r.status, Status::singular);
  EXPECT_TRUE(r.pose.allFinite());
  EXPECT_LT(r.cos_pitch, 1e-16);
  EXPECT_TRUE(J.topRows<3>().allFinite());
  EXPECT_TRUE((J.bottomRightCorner<3, 3>().array().isNaN().all()));
}

TEST(ReferenceContract, NonFiniteInputIsInvalidAndAllNaN) {
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity()}) {
    for (int i = 0; i < 6; ++i) {
      Pose t = pose(1, 2, 3, 0.1, 0.2, 0.3);
      t[i] = bad;
      Jacobian J;
      const PoseResult r = find_implementation("reference")->inverse(t, &J);
      EXPECT_EQ(r.status, Status::invalid_input);
      EXPECT_TRUE(r.pose.array().isNaN().all());
      EXPECT_TRUE(J.array().isNaN().all());
    }
  }
}

TEST(Registry, NamesAreUniqueAndFindable) {
  for (const Implementation* impl : registry()) {
    EXPECT_EQ(find_implementation(impl->name), impl);
    EXPECT_FALSE(impl->summary.empty());
  }
  EXPECT_EQ(find_implementation("no such implementation"), nullptr);
}

TEST(Registry, BatchEntryMatchesScalarEntry) {
  std::vector<Pose> poses = {pose(1, 2, 3, 0.1, 0.2, 0.3), pose(-1, 0, 5, 3, -1, 2)};
  for (const Implementation* impl : registry()) {
    std::vector<PoseResult> out(poses.size());
    std::vector<Jacobian> J(poses.size());
    impl->inverse_many(poses, out, J);
    for (std::size_t i = 0; i < poses.size(); ++i) {
      Jacobian J_scalar;
      const PoseResult r = impl->inverse(poses[i], &J_scalar);
      EXPECT_EQ(out[i].pose, r.pose) << impl->name;
      EXPECT_EQ(J[i], J_scalar) << impl->name;
    }
  }
}

}  // namespace
}  // namespace ominus

namespace ominus {
namespace {

// The contract of docs/design.md §2 for every registered implementation, at the inputs no
// generator draws: non-finite values, and angles of 1e300 rad.
TEST(EveryImplementation, NonFiniteInputIsInvalidAndAllNaN) {
  for (const Implementation* impl : registry())
    for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()})
      for (int i = 0; i < 6; ++i) {
        Pose t;
        t << 1, 2, 3, 0.1, 0.2, 0.3;
        t[i] = bad;
        Jacobian J;
        const PoseResult r = impl->inverse(t, &J);
        EXPECT_EQ(r.status, Status::invalid_input) << impl->name;
        EXPECT_TRUE(r.pose.array().isNaN().all()) << impl->name;
        EXPECT_TRUE(J.array().isNaN().all()) << impl->name;
      }
}

TEST(EveryImplementation, HugeAnglesGiveAFiniteCanonicalPose) {
  for (const Implementation* impl : registry()) {
    Pose t;
    t << 1e12, -1e-300, 3, 1e300, -3e299, 7e300;
    Jacobian J;
    const PoseResult r = impl->inverse(t, &J);
    EXPECT_TRUE(r.pose.allFinite()) << impl->name;
    EXPECT_NE(r.status, Status::invalid_input) << impl->name;
    if (r.status == Status::ok) {
      EXPECT_TRUE(J.allFinite()) << impl->name;
    }
    EXPECT_LE(std::abs(r.pose[kRoll]), std::numbers::pi) << impl->name;
    EXPECT_LE(std::abs(r.pose[kPitch]), std::numbers::pi / 2) << impl->name;
  }
}

}  // namespace
}  // namespace ominus
