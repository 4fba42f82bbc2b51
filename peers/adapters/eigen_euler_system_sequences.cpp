// Eigen 3.4 unsupported/Eigen/EulerAngles with each predefined EulerSystem but
// EulerSystemZYX (eigen_euler_system.cpp judges it in extrinsic 'xyz'):
// EulerAngles<double, EulerSystemABC>(alpha, beta, gamma) is
// R = R_A(alpha) R_B(beta) R_C(gamma), intrinsic 'ABC' in our naming, the
// angles in that order (checked numerically for all 12 systems,
// eigen_sequences_conventions_test.cpp); Isometry3d::inverse(); the angles of
// R^T by EulerAngles' constructor from a matrix (EulerSystem.h,
// CalcEulerAngles_imp), taken as returned.  No Jacobian: value only.
#include <unsupported/Eigen/EulerAngles>

#include "eigen_isometry.hpp"
#include "eigen_sequence.hpp"
#include "ominus/conventions.hpp"
#include "peer.hpp"

namespace ominus::peer {
namespace {

template <class System>
Pose euler_system_inverse(const Pose& t, Jacobian*) {
  using Angles = Eigen::EulerAngles<double, System>;
  const Eigen::Matrix3d R = Angles(t[kRoll], t[kPitch], t[kYaw]).toRotationMatrix();
  const Eigen::Isometry3d inverse = eigen_inverse(t, R);
  const Angles angles(inverse.linear());
  const Eigen::Vector3d p = inverse.translation();
  return pose_of(p.x(), p.y(), p.z(), angles.alpha(), angles.beta(), angles.gamma());
}

}  // namespace

// adapt_value_only: non-finite input gets our contract's result, c' is that of the declared sequence.
#define OMINUS_EIGEN_EULER_SYSTEM_PEER(A, B, C)                                                       \
  extern const Implementation eigen_euler_system_##A##B##C;                                           \
  const Implementation eigen_euler_system_##A##B##C =                                                 \
      adapt_value_only<euler_system_inverse<Eigen::EulerSystem##A##B##C>,                             \
                       Convention{.sequence = intrinsic_sequence(kAxis##A, kAxis##B, kAxis##C)}>(     \
          "eigen_euler_system_" #A #B #C,                                                             \
          "Eigen Isometry3d::inverse, angles by unsupported EulerAngles<double, EulerSystem" #A #B #C \
          ">, intrinsic '" #A #B #C "' (value only)",                                                 \
          kPeerClaim);

OMINUS_EIGEN_EULER_SYSTEM_PEER(X, Y, Z)
OMINUS_EIGEN_EULER_SYSTEM_PEER(X, Z, Y)
OMINUS_EIGEN_EULER_SYSTEM_PEER(Y, X, Z)
OMINUS_EIGEN_EULER_SYSTEM_PEER(Y, Z, X)
OMINUS_EIGEN_EULER_SYSTEM_PEER(Z, X, Y)
OMINUS_EIGEN_EULER_SYSTEM_PEER(X, Y, X)
OMINUS_EIGEN_EULER_SYSTEM_PEER(X, Z, X)
OMINUS_EIGEN_EULER_SYSTEM_PEER(Y, X, Y)
OMINUS_EIGEN_EULER_SYSTEM_PEER(Y, Z, Y)
OMINUS_EIGEN_EULER_SYSTEM_PEER(Z, X, Z)
OMINUS_EIGEN_EULER_SYSTEM_PEER(Z, Y, Z)
#undef OMINUS_EIGEN_EULER_SYSTEM_PEER

}  // namespace ominus::peer
