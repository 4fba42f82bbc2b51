#include "ominus/oracle.hpp"

namespace ominus::oracle {
namespace {

PoseOf<Real> widen(const Pose& t) {
  PoseOf<Real> r;
  for (int i = 0; i < 6; ++i) r[static_cast<std::size_t>(i)] = Real(t[i]);
  return r;
}

Pose narrow(const PoseOf<Real>& t) {
  Pose r;
  for (int i = 0; i < 6; ++i) r[i] = static_cast<double>(t[static_cast<std::size_t>(i)]);
  return r;
}

Jacobian narrow(const JacobianOf<Real>& J) {
  Jacobian r;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      r(i, j) = static_cast<double>(J[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]);
  return r;
}

}  // namespace

InverseJet<Real> inverse_jet(const Pose& t) { return inverse_jet(widen(t)); }

ComposeJet<Real> compose_jet(const Pose& t1, const Pose& t2) { return compose_jet(widen(t1), widen(t2)); }

Inverse inverse(const Pose& t) {
  const InverseJet<Real> jet = inverse_jet(t);
  return {narrow(jet.pose), narrow(jet.J_inv_t), static_cast<double>(jet.cos_pitch)};
}

Compose compose(const Pose& t1, const Pose& t2) {
  const ComposeJet<Real> jet = compose_jet(t1, t2);
  return {narrow(jet.pose), narrow(jet.J_compose_t1), narrow(jet.J_compose_t2), static_cast<double>(jet.cos_pitch)};
}

}  // namespace ominus::oracle
