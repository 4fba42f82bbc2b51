// MRPT's CPose3DPDFGaussian::inverse: the mean and covariance of (-)t for a
// Gaussian pose.  MRPT computes it as (0 - t) through quaternions (6-D Euler
// -> 7-D quaternion pose, inverse composition there, back to 6-D with
// CQuaternion::rpy_and_jacobian), so its mean is not CPose3D's, and its
// covariance is J Sigma J^T with the J those three steps chain together.  J
// is never handed out; jacobian_from_covariance.hpp recovers it from the
// linear map Sigma -> J Sigma J^T (11 calls), sign fixed by the top-left
// block -R^T.
//
// Its (+) is what CPose3DPDFGaussian's += does: the mean by CPose3D's
// composition (R1 R2 and R1 p2 + p1 from the rotation matrices, the angles by
// getYawPitchRoll), J1 and J2 by CPose3DPDF::jacobiansPoseComposition, also
// through quaternions (Euler -> quaternion, quaternion product, back with
// rpy_and_jacobian).
#include <mrpt/poses/CPose3DPDFGaussian.h>

#include "jacobian_from_covariance.hpp"
#include "mrpt_order.hpp"
#include "ominus/nonfinite.hpp"
#include "ominus/rotation.hpp"
#include "peer.hpp"

using ominus::detail::rotation_of;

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
  *J_inv_t = from_mrpt_order(jacobian_from_covariance_map(
      [&](const Covariance& Sigma) { return Covariance(inverse_pdf(mean, Sigma).cov.asEigen()); },
      -rotation_of(result.pose)));
  return result;
}

PoseResult mrpt_pdf_gaussian_compose(const Pose& t1, const Pose& t2, Jacobian* J1, Jacobian* J2) {
  if (!all_finite(t1) || !all_finite(t2)) return invalid_compose_input_result(J1, J2);
  const mrpt::poses::CPose3D x = to_mrpt(t1), u = to_mrpt(t2);
  const PoseResult result = peer_result(from_mrpt(x + u));
  if (J1 == nullptr && J2 == nullptr) return result;
  mrpt::math::CMatrixDouble66 df_dx, df_du;
  mrpt::poses::CPose3DPDF::jacobiansPoseComposition(x, u, df_dx, df_du);
  if (J1 != nullptr) *J1 = from_mrpt_order(df_dx);
  if (J2 != nullptr) *J2 = from_mrpt_order(df_du);
  return result;
}

}  // namespace

extern const Implementation mrpt_pdf_gaussian;
const Implementation mrpt_pdf_gaussian{
    .name = "mrpt_pdf_gaussian",
    .summary = "MRPT CPose3DPDFGaussian::inverse (through quaternions), J recovered from its J Sigma J^T; (+): "
               "CPose3D composition, J1 and J2 by CPose3DPDF::jacobiansPoseComposition",
    .inverse = mrpt_pdf_gaussian_inverse,
    .accuracy = kPeerClaim,
    .compose = mrpt_pdf_gaussian_compose,
    .compose_accuracy = kPeerComposeClaim};

}  // namespace ominus::peer
