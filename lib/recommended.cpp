// The entry points of ominus/ominus.hpp: the implementations the reports
// recommend, behind names that do not change when the recommendation does.
#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>

#include "ominus/compose.hpp"
#include "ominus/ominus.hpp"
#include "ominus/proper_compose.hpp"
#include "ominus/proper_inverse.hpp"
#include "ominus/sequence_one_pose.hpp"
#include "ominus/sequence_reduction.hpp"
#include "ominus/vector_math.hpp"

namespace ominus {
namespace impl {
extern const Implementation analytic;
extern const Implementation simd;
}  // namespace impl

namespace {
// Position of a sequence in kAllSequences, by its axes and kind; -1 where
// the name is not a sequence (an axis twice in a row).
constexpr std::array<int, 54> kIndexByCode = [] {
  std::array<int, 54> index{};
  index.fill(-1);
  for (std::size_t k = 0; k < kAllSequences.size(); ++k) {
    const Sequence& s = kAllSequences[k];
    const int code =
        (static_cast<int>(s.axes[0]) * 9 + static_cast<int>(s.axes[1]) * 3 + static_cast<int>(s.axes[2])) * 2 +
        (s.intrinsic ? 1 : 0);
    index[static_cast<std::size_t>(code)] = static_cast<int>(k);
  }
  return index;
}();

// Out of line and cold, so that building the message costs the entries
// below no registers saved and restored on every call.
[[noreturn, gnu::noinline, gnu::cold]] void throw_not_a_sequence(const char* function) {
  throw std::invalid_argument(std::string(function) + ": not an Euler-angle sequence");
}

inline std::size_t index_checked(Sequence sequence, const char* function) {
  if (!sequence.valid()) throw_not_a_sequence(function);
  const int code = (static_cast<int>(sequence.axes[0]) * 9 + static_cast<int>(sequence.axes[1]) * 3 +
                    static_cast<int>(sequence.axes[2])) *
                       2 +
                   (sequence.intrinsic ? 1 : 0);
  return static_cast<std::size_t>(kIndexByCode[static_cast<std::size_t>(code)]);
}

// One function per sequence, its reduction a constant: D's moves and sign
// flips compile to plain moves and negations (docs/design.md §12.5).  The
// scalar level's: the cores out of line, J through a copy (the levels above
// have sequence_one_pose.cpp's, the core inlined).
template <std::size_t index>
PoseResult inverse_in(const Pose& t, Jacobian* J_inv_t) {
  constexpr detail::SequenceReduction reduction = detail::reduction_of(kAllSequences[index]);
  Jacobian J_core;
  Jacobian* const J = J_inv_t != nullptr ? &J_core : nullptr;
  const Pose core = detail::to_core(reduction, t);
  PoseResult r = reduction.proper ? detail::proper_core_inverse(core, J) : inverse(core, J);
  r.pose = detail::from_core(reduction, r.pose);
  if (J_inv_t != nullptr) detail::jacobian_from_core(reduction, J_core, *J_inv_t);
  return r;
}

template <std::size_t index>
PoseResult compose_in(const Pose& t1, const Pose& t2, Jacobian* J_compose_t1, Jacobian* J_compose_t2) {
  constexpr detail::SequenceReduction reduction = detail::reduction_of(kAllSequences[index]);
  Jacobian J1_core, J2_core;
  Jacobian* const J1 = J_compose_t1 != nullptr ? &J1_core : nullptr;
  Jacobian* const J2 = J_compose_t2 != nullptr ? &J2_core : nullptr;
  const Pose core1 = detail::to_core(reduction, t1), core2 = detail::to_core(reduction, t2);
  PoseResult r = reduction.proper ? detail::proper_core_compose(core1, core2, J1, J2) : compose(core1, core2, J1, J2);
  r.pose = detail::from_core(reduction, r.pose);
  if (J1 != nullptr) detail::jacobian_from_core(reduction, J1_core, *J_compose_t1);
  if (J2 != nullptr) detail::jacobian_from_core(reduction, J2_core, *J_compose_t2);
  return r;
}

template <std::size_t... index>
constexpr std::array<InverseFunction, sizeof...(index)> inverse_table(std::index_sequence<index...>) {
  return {&inverse_in<index>...};
}
template <std::size_t... index>
constexpr std::array<ComposeFunction, sizeof...(index)> compose_table(std::index_sequence<index...>) {
  return {&compose_in<index>...};
}
constexpr auto kInverseIn = inverse_table(std::make_index_sequence<kAllSequences.size()>{});
constexpr auto kComposeIn = compose_table(std::make_index_sequence<kAllSequences.size()>{});
}  // namespace

PoseResult inverse(const Pose& t, Jacobian* J_inv_t) { return impl::analytic.inverse(t, J_inv_t); }

// Through the exact reduction to the sequence's core (docs/design.md §12.5):
// analytic's 'xyz' for Tait-Bryan angles, the 'zyz' core for proper Euler ones.
PoseResult inverse(const Pose& t, Sequence sequence, Jacobian* J_inv_t) {
  if (sequence == kXyz) return inverse(t, J_inv_t);
  const std::size_t index = index_checked(sequence, "ominus::inverse");
  return detail::vector_math::available() ? detail::kInverseInFourLanes[index](t, J_inv_t)
                                          : kInverseIn[index](t, J_inv_t);
}

PoseResult compose(const Pose& t1, const Pose& t2, Jacobian* J_compose_t1, Jacobian* J_compose_t2) {
  return impl::analytic.compose(t1, t2, J_compose_t1, J_compose_t2);
}

PoseResult compose(const Pose& t1, const Pose& t2, Sequence sequence, Jacobian* J_compose_t1, Jacobian* J_compose_t2) {
  if (sequence == kXyz) return compose(t1, t2, J_compose_t1, J_compose_t2);
  const std::size_t index = index_checked(sequence, "ominus::compose");
  return detail::vector_math::available() ? detail::kComposeInFourLanes[index](t1, t2, J_compose_t1, J_compose_t2)
                                          : kComposeIn[index](t1, t2, J_compose_t1, J_compose_t2);
}

void inverse_many(std::span<const Pose> poses, std::span<PoseResult> out, std::span<Jacobian> J_inv_t) {
  impl::simd.inverse_many(poses, out, J_inv_t);
}

void compose_many(std::span<const Pose> t1, std::span<const Pose> t2, std::span<PoseResult> out,
                  std::span<Jacobian> J_compose_t1, std::span<Jacobian> J_compose_t2) {
  impl::simd.compose_many(t1, t2, out, J_compose_t1, J_compose_t2);
}

}  // namespace ominus
