// Eigen 3.4 (Eigen/Geometry) in each of its axis triples (a0, a1, a2) but (2,
// 1, 0), which eigen_euler_angles.cpp judges in extrinsic 'xyz':
// R = AngleAxis(a1, e_a0) AngleAxis(a2, e_a1) AngleAxis(a3, e_a2), intrinsic
// 'A0 A1 A2' in our naming (eigen_sequences_conventions_test.cpp),
// Isometry3d::inverse(), and MatrixBase::eulerAngles(a0, a1, a2) of R^T, in
// its documented ranges [0, pi] x [-pi, pi] x [-pi, pi]: the first angle is
// never negative, so that a2 leaves our canonical range where it would be.
// The angles are taken as Eigen returns them.  No Jacobian: value only.
#include <Eigen/Geometry>

#include "eigen_isometry.hpp"
#include "eigen_sequence.hpp"
#include "ominus/conventions.hpp"
#include "peer.hpp"

namespace ominus::peer {
namespace {

template <int a0, int a1, int a2>
Pose eulerangles_inverse(const Pose& t, Jacobian*) {
  const Eigen::Matrix3d R =
      (Eigen::AngleAxisd(t[kRoll], Eigen::Vector3d::Unit(a0)) *
       Eigen::AngleAxisd(t[kPitch], Eigen::Vector3d::Unit(a1)) * Eigen::AngleAxisd(t[kYaw], Eigen::Vector3d::Unit(a2)))
          .toRotationMatrix();
  const Eigen::Isometry3d inverse = eigen_inverse(t, R);
  const Eigen::Vector3d a = inverse.linear().eulerAngles(a0, a1, a2);
  const Eigen::Vector3d p = inverse.translation();
  return pose_of(p.x(), p.y(), p.z(), a[0], a[1], a[2]);
}

}  // namespace

// adapt_value_only: non-finite input gets our contract's result, c' is that of the declared sequence.
#define OMINUS_EIGEN_EULER_ANGLES_PEER(A, B, C)                                                            \
  extern const Implementation eigen_euler_angles_##A##B##C;                                                \
  const Implementation eigen_euler_angles_##A##B##C =                                                      \
      adapt_value_only<eulerangles_inverse<kEigen##A, kEigen##B, kEigen##C>,                               \
                       Convention{.sequence = intrinsic_sequence(kAxis##A, kAxis##B, kAxis##C)}>(          \
          "eigen_euler_angles_" #A #B #C,                                                                  \
          "Eigen Isometry3d::inverse, angles by eulerAngles(" #A ", " #B ", " #C "), intrinsic '" #A #B #C \
          "', first angle in [0, pi] (value only)",                                                        \
          kPeerClaim);

OMINUS_EIGEN_EULER_ANGLES_PEER(X, Y, Z)
OMINUS_EIGEN_EULER_ANGLES_PEER(X, Z, Y)
OMINUS_EIGEN_EULER_ANGLES_PEER(Y, X, Z)
OMINUS_EIGEN_EULER_ANGLES_PEER(Y, Z, X)
OMINUS_EIGEN_EULER_ANGLES_PEER(Z, X, Y)
OMINUS_EIGEN_EULER_ANGLES_PEER(X, Y, X)
OMINUS_EIGEN_EULER_ANGLES_PEER(X, Z, X)
OMINUS_EIGEN_EULER_ANGLES_PEER(Y, X, Y)
OMINUS_EIGEN_EULER_ANGLES_PEER(Y, Z, Y)
OMINUS_EIGEN_EULER_ANGLES_PEER(Z, X, Z)
OMINUS_EIGEN_EULER_ANGLES_PEER(Z, Y, Z)
#undef OMINUS_EIGEN_EULER_ANGLES_PEER

}  // namespace ominus::peer
