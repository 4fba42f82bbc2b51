// What the two Bullet peers share: t as a btTransform in double precision
// (BT_USE_DOUBLE_PRECISION, defined by peers/CMakeLists.txt for every file
// that includes Bullet), inverted by Bullet.  btMatrix3x3::setEulerZYX(x, y,
// z) takes roll, pitch, yaw about the fixed x, y, z axes, R = Rz Ry Rx
// (setEulerYPR(yaw, pitch, roll) calls it with the arguments reversed).
#pragma once

#include <LinearMath/btTransform.h>

#include "ominus/pose.hpp"

#ifndef BT_USE_DOUBLE_PRECISION
#error "the Bullet peers are built in double precision only"
#endif
static_assert(sizeof(btScalar) == sizeof(double));

namespace ominus::peer {

inline btTransform bullet_inverse(const Pose& t) {
  btMatrix3x3 basis;
  basis.setEulerZYX(t[kRoll], t[kPitch], t[kYaw]);
  return btTransform(basis, btVector3(t[kX], t[kY], t[kZ])).inverse();
}

}  // namespace ominus::peer
