// Convention adapters: another library's (-)t, written in its own conventions,
// behind ominus's Implementation interface, so that every property, the gate
// and the benchmarks judge it in ours.
//
// A Convention says how the other code's 6-vector relates to ours.  Its parts
// compose: the order of the entries (angle order, rotation first), the angle
// unit, the order and layout of the Jacobian's rows and columns, and the
// Euler-angle sequence its angles are in (ominus/sequence.hpp).
//
//   // mylib: (-)t of [x y z yaw pitch roll] in degrees, J in that order.
//   ominus::Pose mylib_inverse(const ominus::Pose& t, ominus::Jacobian* J);
//   constexpr ominus::Convention kMylib{.pose = ominus::kYawPitchRoll, .unit = ominus::AngleUnit::degrees};
//   const ominus::Implementation mylib =
//       ominus::adapt<mylib_inverse, kMylib>("mylib", "mylib's inverse", ominus::kClosedFormClaim);
//
//   // robot: (-)t of [x y z a1 a2 a3], intrinsic 'ZYZ' angles in radians.
//   constexpr ominus::Convention kRobot{.sequence = ominus::kIntrinsicZyz};
//
// Poses as translation + unit quaternion (value only): adapt_quaternion.
#pragma once

#include <array>
#include <functional>
#include <string_view>

#include "ominus/export.hpp"
#include "ominus/implementation.hpp"
#include "ominus/pose.hpp"
#include "ominus/sequence.hpp"

namespace ominus {

// Where each entry of the other code's 6-vector comes from: entry i of
// theirs is our component slot[i] (kX .. kYaw; in a sequence other than
// 'xyz', kRoll, kPitch and kYaw are its a1, a2 and a3).
struct PoseOrder {
  std::array<int, 6> slot;
};
inline constexpr PoseOrder kRollPitchYaw{{kX, kY, kZ, kRoll, kPitch, kYaw}};  // ours
inline constexpr PoseOrder kYawPitchRoll{
    {kX, kY, kZ, kYaw, kPitch, kRoll}};  // MRPT's CPose3D(x, y, z, yaw, pitch, roll)
inline constexpr PoseOrder kRotationFirst{{kRoll, kPitch, kYaw, kX, kY, kZ}};  // [roll pitch yaw x y z]
inline constexpr PoseOrder kRotationFirstYawPitchRoll{{kYaw, kPitch, kRoll, kX, kY, kZ}};

enum class AngleUnit { radians, degrees };

enum class JacobianLayout {
  rows_are_outputs,  // J(i, j) = d out_i / d in_j (ours)
  rows_are_inputs,   // the transpose: J(j, i) = d out_i / d in_j
};

struct Convention {
  PoseOrder pose = kRollPitchYaw;  // the order of the input and output 6-vectors
  AngleUnit unit = AngleUnit::radians;
  PoseOrder jacobian = pose;  // the order of J's rows and columns (usually the pose's)
  JacobianLayout layout = JacobianLayout::rows_are_outputs;
  // The sequence of the angles (docs/design.md §12); the adapted
  // Implementation declares it, and is judged in it.
  Sequence sequence = kXyz;
};

// Conversions between ours and a convention.  Into degrees, each angle is
// first reduced exactly to (-180, 180] (in double-double), so that the
// conversion loses at most an ulp of the reduced angle even for angles of
// millions of turns; radians pass through unchanged.  An angle in degrees
// still reaches the other code with an absolute error of up to ~u rad, which
// next to the output's gimbal lock moves J's angle rows by ~u / c': claim a
// J accuracy that grows as 1/c' (jacobian_lock_power 1) for code in degrees.
OMINUS_API Pose to_convention(const Pose& ours, const Convention& convention);
OMINUS_API Pose from_convention(const Pose& theirs, const Convention& convention);
// J in ours from J in theirs (rows and columns reordered, degrees scaled, transposed).
OMINUS_API Jacobian jacobian_from_convention(const Jacobian& theirs, const Convention& convention);

// Another library's (-)t: their pose in, their pose out; when J is not null,
// also their Jacobian (ignored for value-only code).
using ForeignInverse = Pose (*)(const Pose& t, Jacobian* J);

// The adapted result: non-finite input gets the contract's invalid_input
// result without calling the other code (none defines one); otherwise the
// pose is converted back as returned (not made canonical, so that the
// properties see the other code's own ranges), c' is the distance to lock of
// its rotation in the convention's sequence (|(n'_x, n'_y)| for 'xyz'), and
// the status is singular where c' = 0, else ok.
OMINUS_API PoseResult adapted_inverse(ForeignInverse inverse, const Convention& convention, const Pose& t,
                                      Jacobian* J_inv_t, bool has_jacobian);
// The same for code that carries state, which a function pointer cannot (a
// callable from Python, say).
using ForeignInverseCallback = std::function<Pose(const Pose& t, Jacobian* J)>;
OMINUS_API PoseResult adapted_inverse(const ForeignInverseCallback& inverse, const Convention& convention,
                                      const Pose& t, Jacobian* J_inv_t, bool has_jacobian);

// The entry point for Implementation::inverse of fn in convention c.
template <ForeignInverse fn, Convention c, bool has_jacobian = true>
PoseResult adapted(const Pose& t, Jacobian* J_inv_t) {
  return adapted_inverse(fn, c, t, J_inv_t, has_jacobian);
}

template <ForeignInverse fn, Convention c>
constexpr Implementation adapt(std::string_view name, std::string_view summary, AccuracyClaim claim) {
  return {
      .name = name, .summary = summary, .inverse = &adapted<fn, c, true>, .accuracy = claim, .sequence = c.sequence};
}

// Value only: fn's J argument is always null, and asked for J the adapter fills it with NaN.
template <ForeignInverse fn, Convention c>
constexpr Implementation adapt_value_only(std::string_view name, std::string_view summary, AccuracyClaim claim) {
  return {.name = name,
          .summary = summary,
          .inverse = &adapted<fn, c, false>,
          .accuracy = claim,
          .has_jacobian = false,
          .sequence = c.sequence};
}

// Poses as [x y z] + unit quaternion, value only.
enum class QuaternionOrder {
  wxyz,  // [x y z qw qx qy qz]
  xyzw,  // [x y z qx qy qz qw] (ROS messages, Eigen's coeffs())
};
using QuaternionPose = Eigen::Matrix<double, 7, 1>;
using ForeignQuaternionInverse = QuaternionPose (*)(const QuaternionPose& t);

OMINUS_API QuaternionPose to_quaternion_pose(const Pose& ours, QuaternionOrder order);
// The returned quaternion is normalised first (code that keeps |q| = 1 only
// to rounding is not penalised for it); angles canonical.
OMINUS_API Pose from_quaternion_pose(const QuaternionPose& theirs, QuaternionOrder order);
OMINUS_API PoseResult adapted_quaternion_inverse(ForeignQuaternionInverse inverse, QuaternionOrder order, const Pose& t,
                                                 Jacobian* J_inv_t);
using ForeignQuaternionInverseCallback = std::function<QuaternionPose(const QuaternionPose& t)>;
OMINUS_API PoseResult adapted_quaternion_inverse(const ForeignQuaternionInverseCallback& inverse, QuaternionOrder order,
                                                 const Pose& t, Jacobian* J_inv_t);

template <ForeignQuaternionInverse fn, QuaternionOrder order>
PoseResult adapted_quaternion(const Pose& t, Jacobian* J_inv_t) {
  return adapted_quaternion_inverse(fn, order, t, J_inv_t);
}

template <ForeignQuaternionInverse fn, QuaternionOrder order>
constexpr Implementation adapt_quaternion(std::string_view name, std::string_view summary, AccuracyClaim claim) {
  return {.name = name,
          .summary = summary,
          .inverse = &adapted_quaternion<fn, order>,
          .accuracy = claim,
          .has_jacobian = false};
}

}  // namespace ominus
