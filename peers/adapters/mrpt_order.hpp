// MRPT writes a pose x y z yaw pitch roll (CPose3D(x, y, z, yaw, pitch, roll),
// covariances in that order too); ours is x y z roll pitch yaw.  Its rotation
// is ours, R = Rz(yaw) Ry(pitch) Rx(roll) (peers/tests/mrpt_conventions_test.cpp checks
// it numerically).
#pragma once

#include <mrpt/poses/CPose3D.h>
#include <array>

#include "ominus/pose.hpp"

namespace ominus::peer {

// Index in MRPT's order of each of our indices: swaps roll and yaw, its own inverse.
inline constexpr std::array<int, 6> kMrptIndex = {kX, kY, kZ, kYaw, kPitch, kRoll};

inline mrpt::poses::CPose3D to_mrpt(const Pose& t) {
  return mrpt::poses::CPose3D(t[kX], t[kY], t[kZ], t[kYaw], t[kPitch], t[kRoll]);
}

inline Pose from_mrpt(const mrpt::poses::CPose3D& p) {
  Pose t;
  t << p.x(), p.y(), p.z(), p.roll(), p.pitch(), p.yaw();
  return t;
}

// A 6x6 Jacobian of MRPT's (rows and columns x y z yaw pitch roll) in our order.
template <class MrptMatrix66>
Jacobian from_mrpt_order(const MrptMatrix66& J_mrpt) {
  Jacobian J;
  for (std::size_t i = 0; i < 6; ++i)
    for (std::size_t j = 0; j < 6; ++j)
      J(static_cast<int>(i), static_cast<int>(j)) = J_mrpt(kMrptIndex[i], kMrptIndex[j]);
  return J;
}

}  // namespace ominus::peer
