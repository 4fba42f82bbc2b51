// MRPT's CPose3DPDFGaussian::inverse: the mean and covariance of (-)t for a
// Gaussian pose.  MRPT computes it as (0 - t) through quaternions (6-D Euler
// -> 7-D quaternion pose, inverse composition there, back to 6-D with
// CQuaternion::rpy_and_jacobian), so its mean is not CPose3D's, and its
// covariance is J Sigma J^T with the J those three steps chain together.  J
// is never handed out; jacobian_from_covariance.hpp recovers it from the
// linear map Sigma -> J Sigma J^T (11 calls), sign fixed by the top-left
// block -R^T.
#include <mrpt/poses/CPose3DPDFGaussian.h>

#include "jacobian_from_covariance.hpp"
#include "mrpt_order.hpp"
#include "ominus/nonfinite.hpp"
#include "ominus/rotation.hpp"
#include "peer.hpp"

namespace ominus::peer {
namespace {

mrpt::poses::CPose3DPDFGaussian inverse_pdf(const mrpt::poses::CPose3D& mean, const Covariance& Sigma_mrpt) {
  const mrpt::poses::CPose3DPDFGaussian in(mean, mrpt::math::CMatrixDouble66(Sigma_mrpt));
  mrpt::poses::CPose3DPDFGaussian out;
  in.inverse(out);
  return out;
}

PoseResult mrpt_pdf_gaussian_inverse(const Pose& t, Jacobian* J_inv_t) {
  if (!all_finite(t)) return invalid_input_result(J_inv_t);  // our contract; MRPT has none
  const mrpt::poses::CPose3D mean = to_mrpt(t);
  const PoseResult result = peer_result(from_mrpt(inverse_pdf(mean, Covariance::Zero()).mean));
  if (J_inv_t == nullptr) return result;
  const Jacobian J_mrpt = jacobian_from_covariance_map(
      [&](const Covariance& Sigma) { return Covariance(inverse_pdf(mean, Sigma).cov.asEigen()); },
      -rotation_of(result.pose));
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      (*J_inv_t)(i, j) = J_mrpt(kMrptIndex[static_cast<std::size_t>(i)], kMrptIndex[static_cast<std::size_t>(j)]);
  return result;
}

}  // namespace

extern const Implementation mrpt_pdf_gaussian;
const Implementation mrpt_pdf_gaussian{
    .name = "mrpt_pdf_gaussian",
    .summary = "MRPT CPose3DPDFGaussian::inverse (through quaternions); J recovered from its J Sigma J^T",
    .inverse = mrpt_pdf_gaussian_inverse,
    .accuracy = kPeerClaim};

}  // namespace ominus::peer
