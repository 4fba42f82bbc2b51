// The recovery of J from the map Sigma -> J Sigma J^T: exact to rounding, with
// the right signs, on Jacobians of every shape J(-) takes.
#include <gtest/gtest.h>

#include "conventions_test_support.hpp"
#include "jacobian_from_covariance.hpp"
#include "ominus/rotation.hpp"

using ominus::detail::rotation_of;

namespace ominus::peer {
namespace {

TEST(JacobianFromCovariance, RecoversTheOraclesJacobianWithItsSigns) {
  for (const Pose& t : generic_test_poses()) {
    const oracle::Inverse exact = oracle::inverse(t);
    const Jacobian& J = exact.J_inv_t;
    const Jacobian recovered = jacobian_from_covariance_map(
        [&](const Covariance& Sigma) { return Covariance(J * Sigma * J.transpose()); }, -rotation_of(exact.pose));
    EXPECT_LE((recovered - J).norm(), 16 * kU * J.norm()) << t.transpose();
  }
}

TEST(JacobianFromCovariance, ZeroColumnsStayZeroAndNonFiniteColumnsComeOutNaN) {
  Jacobian J = Jacobian::Identity();
  J.topLeftCorner<3, 3>() *= -1;  // as in J(-) = [-R^T N; 0 Q], the reference's sign
  J.col(4).setZero();
  const Jacobian recovered = jacobian_from_covariance_map(
      [&](const Covariance& Sigma) { return Covariance(J * Sigma * J.transpose()); }, Rotation::Identity() * -1);
  EXPECT_EQ(recovered, J);

  const Jacobian with_nan = jacobian_from_covariance_map(
      [](const Covariance& Sigma) {
        Covariance M = Sigma;
        if (Sigma(2, 2) != 0) M(0, 0) = std::numeric_limits<double>::infinity();
        return M;
      },
      Rotation::Identity());
  EXPECT_TRUE(with_nan.col(2).array().isNaN().all());
  EXPECT_TRUE(with_nan.col(0).allFinite());
}

}  // namespace
}  // namespace ominus::peer
