// Ceres's Jet<double, 6> through our plain value function (euler.hpp's
// inverse_value): the Jacobian is the exact derivative of the floating-point
// computation of (-)t as the definition writes it, as lib/impl/autodiff.cpp
// has it with Eigen's AutoDiffScalar; a different dual-number type, the same
// formula.
#include "ceres_jet.hpp"
#include "ominus/nonfinite.hpp"
#include "peer.hpp"

namespace ominus::peer {
namespace {

PoseResult ceres_jet_value_inverse(const Pose& t, Jacobian* J_inv_t) {
  if (!all_finite(t)) return invalid_input_result(J_inv_t);
  return peer_result(inverse_with_jets([](const auto& pose) { return inverse_value(pose); }, t, J_inv_t));
}

}  // namespace

extern const Implementation ceres_jet_value;
const Implementation ceres_jet_value{.name = "ceres_jet_value",
                                     .summary = "Ceres Jet<double, 6> autodiff through our plain value function",
                                     .inverse = ceres_jet_value_inverse,
                                     .accuracy = kPeerClaim};

}  // namespace ominus::peer
