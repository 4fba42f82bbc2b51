#include "jacobian_from_covariance.hpp"

#include <cmath>
#include <limits>

namespace ominus::peer {

Jacobian jacobian_from_covariance_map(const CovarianceMap& propagate, const Rotation& top_left_reference) {
  Jacobian J = Jacobian::Zero();
  for (int i = 0; i < 6; ++i) {
    Covariance unit = Covariance::Zero();
    unit(i, i) = 1;
    const Covariance M = propagate(unit);  // J_i J_i^T
    if (!M.allFinite()) {
      J.col(i).setConstant(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    int k = 0;
    const double largest = M.diagonal().maxCoeff(&k);
    if (largest > 0) J.col(i) = M.col(k) / std::sqrt(largest);
  }

  int r = 0;  // the largest finite column
  for (int i = 1; i < 6; ++i)
    if (J.col(i).allFinite() && !(J.col(i).squaredNorm() <= J.col(r).squaredNorm())) r = i;
  for (int i = 0; i < 6; ++i) {
    if (i == r || !J.col(i).allFinite() || J.col(i).isZero(0)) continue;
    Covariance pair = Covariance::Zero();
    pair(i, r) = pair(r, i) = 1;
    const Covariance expected = J.col(i) * J.col(r).transpose() + J.col(r) * J.col(i).transpose();
    if (propagate(pair).cwiseProduct(expected).sum() < 0) J.col(i) = -J.col(i);
  }

  if (J.topLeftCorner<3, 3>().cwiseProduct(top_left_reference).sum() < 0) J = -J;
  return J;
}

}  // namespace ominus::peer
