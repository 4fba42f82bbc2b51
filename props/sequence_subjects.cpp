// The subjects of every sequence an implementation declares, and the
// mutants of the sequences' own code (docs/design.md §12).
#include <cmath>
#include <numbers>

#include "ominus/compose.hpp"
#include "ominus/euler.hpp"
#include "ominus/ominus.hpp"
#include "ominus/sequence_reduction.hpp"
#include "subject.hpp"

using ominus::detail::canonical_angle;
using ominus::detail::from_core;
using ominus::detail::jacobian_from_core;
using ominus::detail::reduction_of;
using ominus::detail::SequenceReduction;
using ominus::detail::to_core;

namespace ominus::props {
namespace {

constexpr Sequence kOddExtrinsic{{Axis::x, Axis::z, Axis::y}, false};  // 'xzy': its a2 flips in the core

std::vector<Subject> subjects_in(Sequence sequence, std::span<const Implementation* const> implementations) {
  std::vector<Subject> subjects;
  for (const Implementation* impl : implementations)
    for (const Sequence& declared : sequences_of(*impl))
      if (declared == sequence) subjects.push_back(subject_of(*impl, sequence));
  return subjects;
}

// (-) and (+) of the recommended core through a reduction r that may be wrong.
PoseResult inverse_through(const SequenceReduction& r, const Pose& t, Jacobian* J) {
  Jacobian J_core;
  PoseResult result = inverse(to_core(r, t), detail::core_of(r), J != nullptr ? &J_core : nullptr);
  result.pose = from_core(r, result.pose);
  if (J != nullptr) *J = jacobian_from_core(r, J_core);
  return result;
}
PoseResult compose_through(const SequenceReduction& r, const Pose& t1, const Pose& t2, Jacobian* J1, Jacobian* J2) {
  Jacobian J1_core, J2_core;
  PoseResult result = compose(to_core(r, t1), to_core(r, t2), detail::core_of(r), J1 != nullptr ? &J1_core : nullptr,
                              J2 != nullptr ? &J2_core : nullptr);
  result.pose = from_core(r, result.pose);
  if (J1 != nullptr) *J1 = jacobian_from_core(r, J1_core);
  if (J2 != nullptr) *J2 = jacobian_from_core(r, J2_core);
  return result;
}

Subject analytic_in(Sequence sequence) { return subject_of(*find_implementation("analytic"), sequence); }

// 'xzy' reduced with a2 and y kept: P a reflection (det -1), not a rotation.
Subject parity_sign_dropped() {
  SequenceReduction wrong = reduction_of(kOddExtrinsic);
  wrong.angle_sign[1] = 1;
  wrong.translation_sign[1] = 1;
  Subject m = analytic_in(kOddExtrinsic);
  m.name = "sequence_parity_sign_dropped";
  m.inverse = [wrong](const Pose& t, Jacobian* J) { return inverse_through(wrong, t, J); };
  m.compose = [wrong](const Pose& t1, const Pose& t2, Jacobian* J1, Jacobian* J2) {
    return compose_through(wrong, t1, t2, J1, J2);
  };
  return m;
}

// Intrinsic 'ZYZ' computed as extrinsic 'zyz': a1 and a3 trade places.
Subject intrinsic_as_extrinsic() {
  Subject m = analytic_in(kIntrinsicZyz);
  m.name = "sequence_intrinsic_as_extrinsic";
  m.inverse = [](const Pose& t, Jacobian* J) { return inverse(t, kZyz, J); };
  m.compose = [](const Pose& t1, const Pose& t2, Jacobian* J1, Jacobian* J2) { return compose(t1, t2, kZyz, J1, J2); };
  return m;
}

// The exact-lock rule (a3 = 0, the turn about z all in a1) applied where
// sin a2 < 1e-9, as code that tests "near lock" with a threshold does:
// zyz Rz(a3) Ry(a2) Rz(a1) is Rz(a1 + a3) at a2 = 0, Ry(pi) Rz(a1 - a3) at pi.
Subject lock_branch_next_to_lock() {
  const Sequence sequence = kIntrinsicZxz;
  const SequenceReduction r = reduction_of(sequence);
  Subject m = analytic_in(sequence);
  m.name = "proper_lock_branch_next_to_lock";
  m.inverse = [r, sequence](const Pose& t, Jacobian* J) {
    PoseResult result = inverse(t, sequence, J);
    if (result.status != Status::ok || result.cos_pitch >= 1e-9) return result;
    Pose core = to_core(r, result.pose);
    const double turn = core[kPitch] < std::numbers::pi / 2 ? core[kRoll] + core[kYaw] : core[kRoll] - core[kYaw];
    core[kRoll] = canonical_angle(turn);
    core[kYaw] = 0;
    result.pose = from_core(r, core);
    return result;
  };
  return m;
}

}  // namespace

const std::vector<Subject>& in_tree_subjects_in(Sequence sequence) {
  static std::vector<std::pair<Sequence, std::vector<Subject>>> cache = [] {
    std::vector<std::pair<Sequence, std::vector<Subject>>> all;
    for (const Sequence& s : kAllSequences) all.emplace_back(s, subjects_in(s, in_tree_registry()));
    return all;
  }();
  for (const auto& [s, subjects] : cache)
    if (s == sequence) return subjects;
  throw std::invalid_argument("in_tree_subjects_in: not an Euler-angle sequence");
}

const std::vector<Subject>& sequence_subjects() {
  static const std::vector<Subject> subjects = [] {
    std::vector<Subject> all;
    for (const Implementation* impl : in_tree_registry()) {
      const std::vector<Sequence> declared = sequences_of(*impl);
      for (std::size_t k = 1; k < declared.size(); ++k) all.push_back(subject_of(*impl, declared[k]));
    }
    return all;
  }();
  return subjects;
}

const std::vector<Subject>& sequence_mutants() {
  static const std::vector<Subject> mutants = {parity_sign_dropped(), intrinsic_as_extrinsic(),
                                               lock_branch_next_to_lock()};
  return mutants;
}

}  // namespace ominus::props
