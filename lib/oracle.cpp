#include "ominus/oracle_jet.hpp"

using namespace ominus::detail;  // lib's internals (lib/ominus/)
using namespace ominus::detail::oracle;  // the jets

namespace ominus::oracle {
namespace {

template <class R>
Pose narrow(const PoseOf<R>& t) {
  Pose r;
  for (int i = 0; i < 6; ++i) r[i] = static_cast<double>(t[static_cast<std::size_t>(i)]);
  return r;
}

template <class R>
Jacobian narrow(const JacobianOf<R>& J) {
  Jacobian r;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      r(i, j) = static_cast<double>(J[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]);
  return r;
}

template <class R>
Inverse narrow(const InverseJet<R>& jet) {
  return {narrow(jet.pose), narrow(jet.J_inv_t), static_cast<double>(jet.cos_pitch)};
}

template <class R>
Compose narrow(const ComposeJet<R>& jet) {
  return {narrow(jet.pose), narrow(jet.J_compose_t1), narrow(jet.J_compose_t2), static_cast<double>(jet.cos_pitch)};
}

}  // namespace

Inverse inverse(const Pose& t) {
  const InverseJet<Real> jet = inverse_jet(t);
  if (jet.cos_pitch >= kWideBelowCosPitch) return narrow(jet);
  return narrow(inverse_jet(widen<Wide>(t)));
}

Compose compose(const Pose& t1, const Pose& t2) {
  const ComposeJet<Real> jet = compose_jet(t1, t2);
  if (jet.cos_pitch >= kWideBelowCosPitch) return narrow(jet);
  return narrow(compose_jet(widen<Wide>(t1), widen<Wide>(t2)));
}

}  // namespace ominus::oracle
