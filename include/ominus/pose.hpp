// Pose and Jacobian types shared by every implementation (docs/design.md §1).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string_view>

#include "ominus/export.hpp"

namespace ominus {

// t = [x y z psi theta phi]: translation, then roll (about x), pitch (about y),
// yaw (about z); R = Rz(phi) * Ry(theta) * Rx(psi).
using Pose = Eigen::Matrix<double, 6, 1>;
// Rows are outputs, columns are inputs, both in the pose order above.
using Jacobian = Eigen::Matrix<double, 6, 6>;
using Rotation = Eigen::Matrix3d;
using Translation = Eigen::Vector3d;

// Indices into a Pose, so that code reads as the math does.
enum PoseIndex : int { kX = 0, kY, kZ, kRoll, kPitch, kYaw };

enum class Status : std::uint8_t {
  ok,             // pose and (if asked for) Jacobian are valid
  singular,       // pose valid; the Jacobian does not exist (gimbal lock of the output)
  invalid_input,  // a non-finite input: outputs are NaN
};

OMINUS_API std::string_view to_string(Status status);

// Result of one inverse compounding or compounding.  cos_pitch = cos(theta')
// of the output pose, its distance to gimbal lock (0 at lock), reported
// whatever the status.
struct PoseResult {
  Pose pose;
  double cos_pitch;
  Status status;
};

}  // namespace ominus
