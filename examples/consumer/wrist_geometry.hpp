// The consumer's robot-wrist code: poses as x, y, z and intrinsic Z-Y-Z
// Euler angles in radians, R = Rz(alpha) Ry(beta) Rz(gamma), as arm
// controllers report a tool's orientation.
#pragma once

namespace wrist {

struct Pose {
  double x, y, z;
  double alpha, beta, gamma;  // radians, about z, then the new y, then the new z
};

// The inverse transform: (-R^T p, the Z-Y-Z angles of R^T).
Pose inverse(const Pose& t);

// The same, with a classic bug: the angles read as extrinsic, R = Rz(gamma) Ry(beta) Rz(alpha).
Pose inverse_read_as_extrinsic(const Pose& t);

}  // namespace wrist
