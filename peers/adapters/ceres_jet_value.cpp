// Ceres's Jet through our plain value functions (euler.hpp's inverse_value and
// compose_value): the Jacobians are the exact derivatives of the floating-point
// computation of (-)t and t1 (+) t2 as the definitions write them, as
// lib/impl/autodiff.cpp has them with Eigen's AutoDiffScalar; a different
// dual-number type, the same formulas.
#include "ceres_jet.hpp"
#include "ominus/nonfinite.hpp"
#include "peer.hpp"

using ominus::detail::compose_value;
using ominus::detail::inverse_value;

namespace ominus::peer {
namespace {

PoseResult ceres_jet_value_inverse(const Pose& t, Jacobian* J_inv_t) {
  if (!all_finite(t)) return invalid_input_result(J_inv_t);
  return peer_result(inverse_with_jets([](const auto& pose) { return inverse_value(pose); }, t, J_inv_t));
}

PoseResult ceres_jet_value_compose(const Pose& t1, const Pose& t2, Jacobian* J1, Jacobian* J2) {
  if (!all_finite(t1) || !all_finite(t2)) return invalid_compose_input_result(J1, J2);
  return peer_result(
      compose_with_jets([](const auto& a, const auto& b) { return compose_value(a, b); }, t1, t2, J1, J2));
}

}  // namespace

extern const Implementation ceres_jet_value;
const Implementation ceres_jet_value{
    .name = "ceres_jet_value",
    .summary = "Ceres Jet autodiff through our plain value functions: Jet<double, 6> for (-)t, Jet<double, 12> for (+)",
    .inverse = ceres_jet_value_inverse,
    .accuracy = kPeerClaim,
    .compose = ceres_jet_value_compose,
    .compose_accuracy = kPeerComposeClaim};

}  // namespace ominus::peer
