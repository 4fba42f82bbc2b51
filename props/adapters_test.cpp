// The convention adapters (ominus/conventions.hpp), proven by the catalogue:
// analytic rewritten by hand in another convention and adapted back with the
// right declaration passes every property that applies; the same code with
// one part of its convention mis-declared fails one.  The hand-written
// conversions here share no code with the adapters.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <numbers>
#include <string>

#include "check.hpp"
#include "ominus/conventions.hpp"
#include "ominus/ominus.hpp"
#include "properties.hpp"

namespace ominus::props {
namespace {

constexpr double kDegree = std::numbers::pi / 180;

// Entry i of the foreign 6-vector is our component kFrom[i], times kScale[i].
template <std::size_t n>
using Layout = std::array<int, n>;

// analytic in [x y z yaw pitch roll], degrees, J in that order, rows = outputs.
Pose analytic_ypr_degrees(const Pose& s, Jacobian* J_theirs) {
  Pose t;
  t << s[0], s[1], s[2], s[5] * kDegree, s[4] * kDegree, s[3] * kDegree;
  Jacobian J;
  const Pose r = inverse(t, J_theirs != nullptr ? &J : nullptr).pose;
  if (J_theirs != nullptr) {
    constexpr Layout<6> from{kX, kY, kZ, kYaw, kPitch, kRoll};
    constexpr std::array<double, 6> scale{1, 1, 1, 1 / kDegree, 1 / kDegree, 1 / kDegree};
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 6; ++b) (*J_theirs)(a, b) = scale[a] * J(from[a], from[b]) / scale[b];
  }
  Pose out;
  out << r[0], r[1], r[2], r[kYaw] / kDegree, r[kPitch] / kDegree, r[kRoll] / kDegree;
  return out;
}

// analytic in [roll pitch yaw x y z], radians, J in that order and transposed (rows = inputs).
Pose analytic_rotation_first_transposed(const Pose& s, Jacobian* J_theirs) {
  Pose t;
  t << s[3], s[4], s[5], s[0], s[1], s[2];
  Jacobian J;
  const Pose r = inverse(t, J_theirs != nullptr ? &J : nullptr).pose;
  if (J_theirs != nullptr) {
    constexpr Layout<6> from{kRoll, kPitch, kYaw, kX, kY, kZ};
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 6; ++b) (*J_theirs)(b, a) = J(from[a], from[b]);
  }
  Pose out;
  out << r[kRoll], r[kPitch], r[kYaw], r[0], r[1], r[2];
  return out;
}

// analytic's proper-Euler core (extrinsic 'zyz') as intrinsic 'ZYZ', whose
// (a1, a2, a3) are the core's (a3, a2, a1): the angles and J's angle rows
// and columns reversed.
Pose analytic_intrinsic_zyz(const Pose& s, Jacobian* J_theirs) {
  constexpr Layout<6> from{kX, kY, kZ, kYaw, kPitch, kRoll};
  Pose t;
  for (int i = 0; i < 6; ++i) t[from[i]] = s[i];
  Jacobian J;
  const Pose r = inverse(t, kZyz, J_theirs != nullptr ? &J : nullptr).pose;
  if (J_theirs != nullptr)
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 6; ++b) (*J_theirs)(a, b) = J(from[a], from[b]);
  Pose out;
  for (int i = 0; i < 6; ++i) out[i] = r[from[i]];
  return out;
}

// (-) in [x y z qx qy qz qw] with Eigen's quaternions: q' = q*, p' = -(q* p).
QuaternionPose eigen_quaternion_xyzw(const QuaternionPose& s) {
  const Eigen::Quaterniond q(s[6], s[3], s[4], s[5]);
  const Eigen::Quaterniond inverse = q.conjugate();
  const Eigen::Vector3d p = -(inverse * Eigen::Vector3d(s[0], s[1], s[2]));
  QuaternionPose out;
  out << p, inverse.x(), inverse.y(), inverse.z(), inverse.w();
  return out;
}

// What the adapted code is held to: analytic's claim, with room for the
// conversions of units (an ulp each way, per angle).
constexpr AccuracyClaim kAdaptedClaim{
    .rotation_ulps = 32, .rotation_lock_power = 0, .jacobian_ulps = 64, .jacobian_lock_power = 0, .min_cos_pitch = 0};
// In degrees an input angle reaches the code rounded to a double of degrees,
// an absolute error of up to ~u rad, and J's angle rows move by it times
// their sensitivity, 1/c': J within a few u / c' (measured: 4.5e-7 at
// c' = 3.9e-10 with J held to power 0).  No adapter can avoid it.
constexpr AccuracyClaim kDegreesClaim{
    .rotation_ulps = 32, .rotation_lock_power = 0, .jacobian_ulps = 64, .jacobian_lock_power = 1, .min_cos_pitch = 0};

constexpr Convention kYprDegrees{.pose = kYawPitchRoll, .unit = AngleUnit::degrees};
constexpr Convention kRotationFirstTransposed{.pose = kRotationFirst, .layout = JacobianLayout::rows_are_inputs};

const Implementation ypr_degrees =
    adapt<analytic_ypr_degrees, kYprDegrees>("ypr_degrees", "analytic in yaw-pitch-roll degrees", kDegreesClaim);
const Implementation ypr_degrees_value_only = adapt_value_only<analytic_ypr_degrees, kYprDegrees>(
    "ypr_degrees_value_only", "the same, value only", kDegreesClaim);
const Implementation rotation_first = adapt<analytic_rotation_first_transposed, kRotationFirstTransposed>(
    "rotation_first_transposed", "analytic rotation first, J transposed", kAdaptedClaim);
const Implementation quaternion_xyzw = adapt_quaternion<eigen_quaternion_xyzw, QuaternionOrder::xyzw>(
    "quaternion_xyzw", "Eigen quaternions, [x y z qx qy qz qw]", kAdaptedClaim);

// Mis-declared: one part of the convention wrong each.
const Implementation ypr_declared_rpy = adapt<analytic_ypr_degrees, Convention{.unit = AngleUnit::degrees}>(
    "ypr_declared_rpy", "angle order mis-declared", kDegreesClaim);
const Implementation ypr_declared_radians = adapt<analytic_ypr_degrees, Convention{.pose = kYawPitchRoll}>(
    "ypr_declared_radians", "unit mis-declared", kAdaptedClaim);
const Implementation rotation_first_declared_untransposed =
    adapt<analytic_rotation_first_transposed, Convention{.pose = kRotationFirst}>(
        "rotation_first_declared_untransposed", "J layout mis-declared", kAdaptedClaim);
const Implementation rotation_first_declared_translation_first_J =
    adapt<analytic_rotation_first_transposed,
          Convention{.pose = kRotationFirst, .jacobian = kRollPitchYaw, .layout = JacobianLayout::rows_are_inputs}>(
        "rotation_first_declared_translation_first_J", "J order mis-declared", kAdaptedClaim);
// [x y z yaw pitch roll] in degrees is also intrinsic 'ZYX' in the order of its name.
const Implementation ypr_as_intrinsic_zyx =
    adapt<analytic_ypr_degrees, Convention{.unit = AngleUnit::degrees, .sequence = kIntrinsicZyx}>(
        "ypr_as_intrinsic_zyx", "yaw-pitch-roll degrees declared as intrinsic ZYX", kDegreesClaim);
const Implementation intrinsic_zyz = adapt<analytic_intrinsic_zyz, Convention{.sequence = kIntrinsicZyz}>(
    "intrinsic_zyz", "analytic's zyz core as intrinsic ZYZ", kAdaptedClaim);
const Implementation intrinsic_zyz_declared_extrinsic = adapt<analytic_intrinsic_zyz, Convention{.sequence = kZyz}>(
    "intrinsic_zyz_declared_extrinsic", "sequence mis-declared: intrinsic read as extrinsic", kAdaptedClaim);
const Implementation ypr_declared_intrinsic_xyz =
    adapt<analytic_ypr_degrees,
          Convention{.unit = AngleUnit::degrees, .sequence = Sequence{{Axis::x, Axis::y, Axis::z}, true}}>(
        "ypr_declared_intrinsic_xyz", "sequence mis-declared: ZYX as XYZ", kDegreesClaim);
const Implementation quaternion_declared_wxyz = adapt_quaternion<eigen_quaternion_xyzw, QuaternionOrder::wxyz>(
    "quaternion_declared_wxyz", "quaternion order mis-declared", kAdaptedClaim);

// The properties that apply and fail on the subject (all of them run).
std::string failing_properties(const Implementation& implementation, bool failure_is_expected) {
  const Subject subject = subject_of(implementation);
  std::string failing;
  int ran = 0;
  for (const Property& p : properties()) {
    if (!applies(p, subject)) continue;
    ++ran;
    const CheckOutcome outcome = run_property(
        p, subject, {.seed = 1, .failure_is_expected = failure_is_expected, .shrink = !failure_is_expected});
    if (!outcome.passed) failing += std::string(p.name) + (failure_is_expected ? " " : ":\n" + outcome.message + "\n");
  }
  EXPECT_GE(ran, 6) << implementation.name;
  return failing;
}

void passes_everything(const Implementation& implementation) {
  EXPECT_EQ(failing_properties(implementation, false), "") << implementation.name;
}

void fails_something(const Implementation& implementation) {
  const std::string failing = failing_properties(implementation, true);
  EXPECT_NE(failing, "") << implementation.name << " passed every property";
  std::cout << implementation.name << " fails: " << failing << "\n";
}

TEST(Adapters, YawPitchRollDegreesPassesEveryProperty) { passes_everything(ypr_degrees); }
TEST(Adapters, ValueOnlyPassesEveryPropertyThatApplies) { passes_everything(ypr_degrees_value_only); }
TEST(Adapters, RotationFirstTransposedJacobianPassesEveryProperty) { passes_everything(rotation_first); }
TEST(Adapters, QuaternionXyzwPassesEveryPropertyThatApplies) { passes_everything(quaternion_xyzw); }

TEST(Adapters, IntrinsicZyxDegreesPassesEveryProperty) { passes_everything(ypr_as_intrinsic_zyx); }
TEST(Adapters, IntrinsicZyzPassesEveryProperty) { passes_everything(intrinsic_zyz); }
TEST(Adapters, MisdeclaredIntrinsicAsExtrinsicFails) { fails_something(intrinsic_zyz_declared_extrinsic); }
TEST(Adapters, MisdeclaredSequenceFails) { fails_something(ypr_declared_intrinsic_xyz); }

TEST(Adapters, MisdeclaredAngleOrderFails) { fails_something(ypr_declared_rpy); }
TEST(Adapters, MisdeclaredUnitFails) { fails_something(ypr_declared_radians); }
TEST(Adapters, MisdeclaredJacobianLayoutFails) { fails_something(rotation_first_declared_untransposed); }
TEST(Adapters, MisdeclaredJacobianOrderFails) { fails_something(rotation_first_declared_translation_first_J); }
TEST(Adapters, MisdeclaredQuaternionOrderFails) { fails_something(quaternion_declared_wxyz); }

// Value only: asked for J, NaN; the Jacobian properties do not apply.
TEST(Adapters, ValueOnlyGetsNoJacobianProperty) {
  const Subject subject = subject_of(ypr_degrees_value_only);
  for (const Property& p : properties()) {
    if (p.judges == Judges::jacobian) {
      EXPECT_FALSE(applies(p, subject)) << p.name;
    }
  }
  Jacobian J;
  ypr_degrees_value_only.inverse(Pose::Constant(0.5), &J);
  EXPECT_TRUE(J.array().isNaN().all());
}

// Degrees: an angle of a million turns converts with the accuracy of its
// remainder (glibc's sin and cos reduce exactly); t * (180 / pi) in plain
// doubles would be off by ~1e-9 rad.
TEST(Adapters, DegreesOfHugeAnglesAreReducedExactly) {
  Pose t = Pose::Zero();
  t[kRoll] = 2e6 * std::numbers::pi + 0.25;
  const double degrees = to_convention(t, Convention{.unit = AngleUnit::degrees})[kRoll];
  EXPECT_LE(std::abs(degrees), 180);
  EXPECT_NEAR(std::sin(degrees * kDegree), std::sin(t[kRoll]), 1e-15);
  EXPECT_NEAR(std::cos(degrees * kDegree), std::cos(t[kRoll]), 1e-15);
}

}  // namespace
}  // namespace ominus::props
