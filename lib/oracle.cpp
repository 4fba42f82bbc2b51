#include <stdexcept>

#include "ominus/oracle_jet.hpp"
#include "ominus/sequence_reduction.hpp"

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

Inverse core_inverse(const Pose& t, bool proper) {
  const InverseJet<Real> jet = inverse_jet(t, proper);
  if (jet.cos_pitch >= kWideBelowCosPitch) return narrow(jet);
  return narrow(inverse_jet(widen<Wide>(t), proper));
}

Compose core_compose(const Pose& t1, const Pose& t2, bool proper) {
  const ComposeJet<Real> jet = compose_jet(t1, t2, proper);
  if (jet.cos_pitch >= kWideBelowCosPitch) return narrow(jet);
  return narrow(compose_jet(widen<Wide>(t1), widen<Wide>(t2), proper));
}

SequenceReduction reduction_checked(Sequence sequence) {
  if (!sequence.valid()) throw std::invalid_argument("ominus::oracle: not an Euler-angle sequence");
  return reduction_of(sequence);
}

}  // namespace

Inverse inverse(const Pose& t) { return core_inverse(t, false); }

Compose compose(const Pose& t1, const Pose& t2) { return core_compose(t1, t2, false); }

// Through the exact reduction to the sequence's core (docs/design.md §12.5):
// the cores' jets are the definitions, D only moves entries and flips signs.
Inverse inverse(const Pose& t, Sequence sequence) {
  const SequenceReduction r = reduction_checked(sequence);
  Inverse core = core_inverse(to_core(r, t), r.proper);
  return {from_core(r, core.pose), jacobian_from_core(r, core.J_inv_t), core.cos_pitch};
}

Compose compose(const Pose& t1, const Pose& t2, Sequence sequence) {
  const SequenceReduction r = reduction_checked(sequence);
  Compose core = core_compose(to_core(r, t1), to_core(r, t2), r.proper);
  return {from_core(r, core.pose), jacobian_from_core(r, core.J_compose_t1), jacobian_from_core(r, core.J_compose_t2),
          core.cos_pitch};
}

}  // namespace ominus::oracle
