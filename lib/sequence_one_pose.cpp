// The one-pose (-) and (+) of each Euler-angle sequence with the
// transcendentals of vector_math.hpp (sequence_one_pose.hpp): one function
// per sequence, its reduction a constant, the core ('xyz' of
// analytic_one_pose.hpp or 'zyz' of proper_one_pose.hpp) inlined into it,
// so that D's moves and sign flips are plain moves and negations of the
// core's own values and J is written once.  The same operations as the core
// alone, only moved and negated: the bits of the core's result through D,
// which are those of simd's batch lane (docs/design.md §12.5).
#include "ominus/sequence_one_pose.hpp"

#include <cstddef>
#include <limits>
#include <utility>

#include "ominus/analytic_one_pose.hpp"
#include "ominus/nonfinite.hpp"
#include "ominus/proper_one_pose.hpp"
#include "ominus/sequence_reduction.hpp"
#include "ominus/vector_math.hpp"

namespace ominus::detail {
namespace {

// A core's non-finite result (invalid_input_result's NaNs) as it leaves
// through D: every entry to the sink, so that J's signs are D's as for any
// other output.
template <class Put>
void put_nan_everywhere(Put&& put) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  for (int column = 0; column < 6; ++column)
    for (int row = 0; row < 6; ++row) put(row, column, nan);
}

template <std::size_t index>
PoseResult inverse_through_core(const Pose& t, Jacobian* J_inv_t) {
  constexpr SequenceReduction reduction = reduction_of(kAllSequences[index]);
  constexpr auto sink = in_sequence<reduction>;
  PoseResult r;
  if (!all_finite(t)) {
    r = invalid_input_result(nullptr);
    if (J_inv_t != nullptr) put_nan_everywhere(sink(J_inv_t));
  } else {
    const Pose core = to_core(reduction, t);
    if constexpr (reduction.proper)
      r = proper_core_inverse_of<FourLanes>(core, J_inv_t, sink);
    else
      r = analytic_inverse_of<FourLanes>(core, J_inv_t, sink);
  }
  r.pose = from_core(reduction, r.pose);
  return r;
}

template <std::size_t index>
PoseResult compose_through_core(const Pose& t1, const Pose& t2, Jacobian* J1, Jacobian* J2) {
  constexpr SequenceReduction reduction = reduction_of(kAllSequences[index]);
  constexpr auto sink = in_sequence<reduction>;
  PoseResult r;
  if (!all_finite(t1) || !all_finite(t2)) {
    r = invalid_input_result(nullptr);
    if (J1 != nullptr) put_nan_everywhere(sink(J1));
    if (J2 != nullptr) put_nan_everywhere(sink(J2));
  } else {
    const Pose core1 = to_core(reduction, t1), core2 = to_core(reduction, t2);
    if constexpr (reduction.proper)
      r = proper_core_compose_of<FourLanes>(core1, core2, J1, J2, sink);
    else
      r = analytic_compose_of<FourLanes>(core1, core2, J1, J2, sink);
  }
  r.pose = from_core(reduction, r.pose);
  return r;
}

// Compiled for AVX2 + FMA as one function each, every helper inlined, as
// analytic.cpp's one-pose entries and with the same flags (no contraction
// into fma: lib/CMakeLists.txt), so that each value is the one the core
// alone computes.  The proper-Euler core without SLP vectorisation, as
// proper_inverse.cpp compiles it.
template <std::size_t index>
[[gnu::target("avx2,fma"), gnu::flatten]] PoseResult tait_bryan_inverse(const Pose& t, Jacobian* J_inv_t) {
  return inverse_through_core<index>(t, J_inv_t);
}
template <std::size_t index>
[[gnu::target("avx2,fma"), gnu::flatten, gnu::optimize("no-tree-slp-vectorize")]] PoseResult proper_inverse(
    const Pose& t, Jacobian* J_inv_t) {
  return inverse_through_core<index>(t, J_inv_t);
}
template <std::size_t index>
[[gnu::target("avx2,fma"), gnu::flatten]] PoseResult tait_bryan_compose(const Pose& t1, const Pose& t2, Jacobian* J1,
                                                                        Jacobian* J2) {
  return compose_through_core<index>(t1, t2, J1, J2);
}
template <std::size_t index>
[[gnu::target("avx2,fma"), gnu::flatten, gnu::optimize("no-tree-slp-vectorize")]] PoseResult proper_compose(
    const Pose& t1, const Pose& t2, Jacobian* J1, Jacobian* J2) {
  return compose_through_core<index>(t1, t2, J1, J2);
}

template <std::size_t index>
constexpr InverseFunction inverse_entry() {
  if constexpr (reduction_of(kAllSequences[index]).proper)
    return &proper_inverse<index>;
  else
    return &tait_bryan_inverse<index>;
}
template <std::size_t index>
constexpr ComposeFunction compose_entry() {
  if constexpr (reduction_of(kAllSequences[index]).proper)
    return &proper_compose<index>;
  else
    return &tait_bryan_compose<index>;
}

template <std::size_t... index>
constexpr std::array<InverseFunction, sizeof...(index)> inverse_table(std::index_sequence<index...>) {
  return {inverse_entry<index>()...};
}
template <std::size_t... index>
constexpr std::array<ComposeFunction, sizeof...(index)> compose_table(std::index_sequence<index...>) {
  return {compose_entry<index>()...};
}

}  // namespace

const std::array<InverseFunction, kAllSequences.size()> kInverseInFourLanes =
    inverse_table(std::make_index_sequence<kAllSequences.size()>{});
const std::array<ComposeFunction, kAllSequences.size()> kComposeInFourLanes =
    compose_table(std::make_index_sequence<kAllSequences.size()>{});

}  // namespace ominus::detail
