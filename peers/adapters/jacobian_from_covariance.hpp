// A library that propagates covariances but does not hand out its Jacobian
// (MRPT's CPose3DPDFGaussian::inverse: Sigma -> J Sigma J^T) still determines
// J, up to one global sign, through that map:
//  - Sigma = e_i e_i^T gives J_i J_i^T (J_i: column i), so J_i up to its sign:
//    J_i = M(:, k) / sqrt(M(k, k)) at the largest diagonal entry k;
//  - Sigma = e_i e_r^T + e_r e_i^T gives J_i J_r^T + J_r J_i^T, which fixes the
//    sign of J_i relative to a reference column r (the largest): the product
//    flips sign with J_i, and its norm is >= sqrt(2) |J_i| |J_r|, so the sign is
//    never a toss-up while both columns are non-zero;
//  - J and -J give the same map: the caller supplies a matrix its top-left 3x3
//    block must correlate positively with (for J(-): -R^T).
// 11 evaluations of the map.  Exact in exact arithmetic; in floating point
// each entry carries the map's own rounding plus ~2 u from the square root and
// the division.  A column the map makes non-finite comes out NaN.
#pragma once

#include <functional>

#include "ominus/pose.hpp"

namespace ominus::peer {

using Covariance = Eigen::Matrix<double, 6, 6>;
using CovarianceMap = std::function<Covariance(const Covariance& Sigma)>;

Jacobian jacobian_from_covariance_map(const CovarianceMap& propagate, const Rotation& top_left_reference);

}  // namespace ominus::peer
