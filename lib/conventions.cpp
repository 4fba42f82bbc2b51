// The convention adapters of ominus/conventions.hpp.
#include "ominus/conventions.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "ominus/euler.hpp"
#include "ominus/nonfinite.hpp"
#include "ominus/proper_euler.hpp"
#include "ominus/quaternion_math.hpp"
#include "ominus/sequence_reduction.hpp"
#include "ominus/sequence_rotation.hpp"

using namespace ominus::detail;  // lib's internals (lib/ominus/)

namespace ominus {
namespace {

// 180 / pi as a double-double, and pi / 180 rounded once.
constexpr double kDegreesPerRadian = 57.29577951308232;
constexpr double kDegreesPerRadianLow = -1.9878495670576283e-15;
constexpr double kRadiansPerDegree = std::numbers::pi / 180;

bool is_angle(int component) { return component >= kRoll; }

// An angle in radians as degrees in (-180, 180]: the product in double-double,
// then reduced modulo 360 exactly (fmod is exact), so that a huge angle keeps
// the accuracy of its remainder.  (Beyond 1e300 rad, where the product would
// overflow, it is first reduced by the rounded 2 pi: no accuracy is claimed
// for angles that large, only a finite result.)
double to_degrees(double radians) {
  if (std::abs(radians) > 1e300) radians = std::remainder(radians, 2 * std::numbers::pi);
  const double high = radians * kDegreesPerRadian;
  const double low = std::fma(radians, kDegreesPerRadian, -high) + radians * kDegreesPerRadianLow;
  double degrees = std::fmod(high, 360.0) + std::fmod(low, 360.0);
  degrees = std::fmod(degrees, 360.0);
  if (degrees > 180) degrees -= 360;
  if (degrees <= -180) degrees += 360;
  return degrees;
}

double scale_of(int component, AngleUnit unit) {
  return is_angle(component) && unit == AngleUnit::degrees ? kDegreesPerRadian : 1.0;
}

// c' from the rotation (so that angles outside the canonical ranges are not
// penalised), through the exact reduction to the sequence's core.
PoseResult result_of(const Pose& pose, Sequence sequence = kXyz) {
  const SequenceReduction reduction = reduction_of(sequence);
  const Pose core = to_core(reduction, pose);
  const double cos_pitch = reduction.proper ? proper_lock_distance_of(rotation_of(kZyz, core[3], core[4], core[5]))
                                            : cos_pitch_of(rotation_from_euler(core[3], core[4], core[5]));
  return {pose, cos_pitch, cos_pitch > 0 ? Status::ok : Status::singular};
}

}  // namespace

Pose to_convention(const Pose& ours, const Convention& convention) {
  Pose theirs;
  for (int i = 0; i < 6; ++i) {
    const int component = convention.pose.slot[static_cast<std::size_t>(i)];
    const double value = ours[component];
    theirs[i] = is_angle(component) && convention.unit == AngleUnit::degrees ? to_degrees(value) : value;
  }
  return theirs;
}

Pose from_convention(const Pose& theirs, const Convention& convention) {
  Pose ours;
  for (int i = 0; i < 6; ++i) {
    const int component = convention.pose.slot[static_cast<std::size_t>(i)];
    ours[component] =
        is_angle(component) && convention.unit == AngleUnit::degrees ? theirs[i] * kRadiansPerDegree : theirs[i];
  }
  return ours;
}

Jacobian jacobian_from_convention(const Jacobian& theirs, const Convention& convention) {
  const Jacobian J_theirs =
      convention.layout == JacobianLayout::rows_are_inputs ? Jacobian(theirs.transpose()) : theirs;
  Jacobian ours;
  for (int a = 0; a < 6; ++a) {
    const int output = convention.jacobian.slot[static_cast<std::size_t>(a)];
    for (int b = 0; b < 6; ++b) {
      const int input = convention.jacobian.slot[static_cast<std::size_t>(b)];
      // theirs = d(s_out out) / d(s_in in), so d out / d in = theirs s_in / s_out.
      ours(output, input) = J_theirs(a, b) * scale_of(input, convention.unit) / scale_of(output, convention.unit);
    }
  }
  return ours;
}

namespace {
template <typename Inverse>
PoseResult adapted_inverse_of(const Inverse& inverse, const Convention& convention, const Pose& t, Jacobian* J_inv_t,
                              bool has_jacobian) {
  if (!all_finite(t)) return invalid_input_result(J_inv_t);
  Jacobian J_theirs;
  const bool with_jacobian = J_inv_t != nullptr && has_jacobian;
  const Pose theirs = inverse(to_convention(t, convention), with_jacobian ? &J_theirs : nullptr);
  if (with_jacobian) *J_inv_t = jacobian_from_convention(J_theirs, convention);
  if (J_inv_t != nullptr && !has_jacobian) J_inv_t->setConstant(std::numeric_limits<double>::quiet_NaN());
  return result_of(from_convention(theirs, convention), convention.sequence);
}
}  // namespace

PoseResult adapted_inverse(ForeignInverse inverse, const Convention& convention, const Pose& t, Jacobian* J_inv_t,
                           bool has_jacobian) {
  return adapted_inverse_of(inverse, convention, t, J_inv_t, has_jacobian);
}

PoseResult adapted_inverse(const ForeignInverseCallback& inverse, const Convention& convention, const Pose& t,
                           Jacobian* J_inv_t, bool has_jacobian) {
  return adapted_inverse_of(inverse, convention, t, J_inv_t, has_jacobian);
}

namespace {
using quaternion_math::Quaternion;

Quaternion unpack(const QuaternionPose& t, QuaternionOrder order) {
  return order == QuaternionOrder::wxyz ? Quaternion{t[3], t[4], t[5], t[6]} : Quaternion{t[6], t[3], t[4], t[5]};
}
}  // namespace

QuaternionPose to_quaternion_pose(const Pose& ours, QuaternionOrder order) {
  using namespace quaternion_math;
  const Quaternion q =
      normalized(from_euler(half_angle(ours[kRoll]), half_angle(ours[kPitch]), half_angle(ours[kYaw])));
  QuaternionPose theirs;
  theirs.head<3>() = ours.head<3>();
  if (order == QuaternionOrder::wxyz)
    theirs.tail<4>() << q.w, q.x, q.y, q.z;
  else
    theirs.tail<4>() << q.x, q.y, q.z, q.w;
  return theirs;
}

Pose from_quaternion_pose(const QuaternionPose& theirs, QuaternionOrder order) {
  using namespace quaternion_math;
  const Quaternion q = normalized(unpack(theirs, order));
  const QuaternionAngles angles = angles_of(q, half_angle_factors(q), matrix_of(q));
  Pose ours;
  ours << theirs.head<3>(), angles.roll, angles.pitch, angles.yaw;
  return ours;
}

namespace {
template <typename Inverse>
PoseResult adapted_quaternion_inverse_of(const Inverse& inverse, QuaternionOrder order, const Pose& t,
                                         Jacobian* J_inv_t) {
  if (!all_finite(t)) return invalid_input_result(J_inv_t);
  if (J_inv_t != nullptr) J_inv_t->setConstant(std::numeric_limits<double>::quiet_NaN());
  return result_of(from_quaternion_pose(inverse(to_quaternion_pose(t, order)), order));
}
}  // namespace

PoseResult adapted_quaternion_inverse(ForeignQuaternionInverse inverse, QuaternionOrder order, const Pose& t,
                                      Jacobian* J_inv_t) {
  return adapted_quaternion_inverse_of(inverse, order, t, J_inv_t);
}

PoseResult adapted_quaternion_inverse(const ForeignQuaternionInverseCallback& inverse, QuaternionOrder order,
                                      const Pose& t, Jacobian* J_inv_t) {
  return adapted_quaternion_inverse_of(inverse, order, t, J_inv_t);
}

}  // namespace ominus
