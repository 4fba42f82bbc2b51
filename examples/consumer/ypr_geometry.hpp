// The consumer's own pose code, as a robotics codebase has it: poses as
// x, y, z, yaw, pitch, roll in degrees, R = Rz(yaw) Ry(pitch) Rx(roll).
#pragma once

namespace ypr {

struct Pose {
  double x, y, z;
  double yaw, pitch, roll;  // degrees
};

// The inverse transform: (-R^T p, angles of R^T).
Pose inverse(const Pose& t);

// The same, with a classic bug: the translation rotated by R, not R^T.
Pose inverse_with_unrotated_bug(const Pose& t);

}  // namespace ypr
