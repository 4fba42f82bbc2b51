// Orocos KDL in its own Euler sequences: Rotation::EulerZYZ(alpha, beta,
// gamma) = Rz(alpha) Ry(beta) Rz(gamma) about moving axes, intrinsic 'ZYZ',
// read back by Rotation::GetEulerZYZ (beta in [0, pi]); Rotation::EulerZYX(
// alpha, beta, gamma) = RPY(gamma, beta, alpha) = Rz(alpha) Ry(beta)
// Rx(gamma), intrinsic 'ZYX', read back by GetEulerZYX (GetRPY with the
// angles reversed).  Frame::Inverse() for (-)t (kdl_conventions_test.cpp
// checks both sequences numerically).  No Jacobian: value only.
#include <kdl/frames.hpp>

#include "ominus/conventions.hpp"
#include "ominus/sequence.hpp"
#include "peer.hpp"

namespace ominus::peer {
namespace {

using Build = KDL::Rotation (*)(double, double, double);
using Read = void (KDL::Rotation::*)(double&, double&, double&) const;

template <Build build, Read read>
Pose kdl_euler_inverse(const Pose& t, Jacobian*) {
  const KDL::Frame inverse =
      KDL::Frame(build(t[kRoll], t[kPitch], t[kYaw]), KDL::Vector(t[kX], t[kY], t[kZ])).Inverse();
  double a1 = 0, a2 = 0, a3 = 0;
  (inverse.M.*read)(a1, a2, a3);
  return pose_of(inverse.p.x(), inverse.p.y(), inverse.p.z(), a1, a2, a3);
}

}  // namespace

extern const Implementation kdl_euler_zyz;
const Implementation kdl_euler_zyz =
    adapt_value_only<kdl_euler_inverse<&KDL::Rotation::EulerZYZ, &KDL::Rotation::GetEulerZYZ>,
                     Convention{.sequence = kIntrinsicZyz}>(
        "kdl_euler_zyz", "Orocos KDL Frame::Inverse, Rotation::EulerZYZ and GetEulerZYZ, intrinsic 'ZYZ' (value only)",
        kPeerClaim);

extern const Implementation kdl_euler_zyx;
const Implementation kdl_euler_zyx =
    adapt_value_only<kdl_euler_inverse<&KDL::Rotation::EulerZYX, &KDL::Rotation::GetEulerZYX>,
                     Convention{.sequence = kIntrinsicZyx}>(
        "kdl_euler_zyx", "Orocos KDL Frame::Inverse, Rotation::EulerZYX and GetEulerZYX, intrinsic 'ZYX' (value only)",
        kPeerClaim);

}  // namespace ominus::peer
