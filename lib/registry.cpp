#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <new>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "ominus/implementation.hpp"

namespace ominus::impl {
#define OMINUS_IMPLEMENTATION(name) extern const Implementation name;
#include "extra_implementations.list"
#include "implementations.list"
#undef OMINUS_IMPLEMENTATION
}  // namespace ominus::impl

namespace ominus {
namespace {
// The order of the two lists is the registry's (in-tree first): not for sorting.
// clang-format off
constexpr std::array kRegistry = {
#define OMINUS_IMPLEMENTATION(name) &impl::name,
#include "implementations.list"
#include "extra_implementations.list"
#undef OMINUS_IMPLEMENTATION
};
// clang-format on
// The in-tree ones come first.
constexpr std::size_t kInTree = std::size({
#define OMINUS_IMPLEMENTATION(name) &impl::name,
#include "implementations.list"
#undef OMINUS_IMPLEMENTATION
});

// The compiled-in ones, then those registered at run time.
std::vector<const Implementation*>& all() {
  static std::vector<const Implementation*> list(kRegistry.begin(), kRegistry.end());
  return list;
}
}  // namespace

std::span<const Implementation* const> registry() { return all(); }
std::span<const Implementation* const> in_tree_registry() { return std::span(kRegistry).first(kInTree); }

std::vector<Sequence> sequences_of(const Implementation& implementation) {
  if (implementation.inverse_in_sequence == nullptr) return {implementation.sequence};
  std::vector<Sequence> sequences{implementation.sequence};
  for (const Sequence& sequence : kAllSequences)
    if (sequence != implementation.sequence) sequences.push_back(sequence);
  return sequences;
}

const Implementation* find_implementation(std::string_view name) {
  const auto it = std::find_if(all().begin(), all().end(), [&](const Implementation* i) { return i->name == name; });
  return it == all().end() ? nullptr : *it;
}

void register_implementation(const Implementation& implementation) {
  if (implementation.name.empty()) throw std::invalid_argument("ominus: an implementation needs a name");
  if (find_implementation(implementation.name) != nullptr)
    throw std::invalid_argument("ominus: an implementation named '" + std::string(implementation.name) +
                                "' is already registered");
  all().push_back(&implementation);
}

void Implementation::inverse_many(std::span<const Pose> poses, std::span<PoseResult> out,
                                  std::span<Jacobian> J_inv_t) const {
  assert(out.size() == poses.size() && (J_inv_t.empty() || J_inv_t.size() == poses.size()));
  if (inverse_batch != nullptr) {
    inverse_batch(poses, out, J_inv_t);
    return;
  }
  const bool with_jacobian = !J_inv_t.empty();
  // Constructed in place from the returned value, so that the implementation
  // writes its result straight into out[i].  An assignment would copy it from
  // a temporary just written, double by double, with paired loads, which
  // cannot be forwarded from those stores: a stall per pose.  (PoseResult is
  // trivially destructible.)
  static_assert(std::is_trivially_destructible_v<PoseResult>);
  for (std::size_t i = 0; i < poses.size(); ++i)
    ::new (static_cast<void*>(&out[i])) PoseResult(inverse(poses[i], with_jacobian ? &J_inv_t[i] : nullptr));
}

void Implementation::compose_many(std::span<const Pose> t1, std::span<const Pose> t2, std::span<PoseResult> out,
                                  std::span<Jacobian> J1, std::span<Jacobian> J2) const {
  assert(t2.size() == t1.size() && out.size() == t1.size());
  assert((J1.empty() || J1.size() == t1.size()) && (J2.empty() || J2.size() == t1.size()));
  if (compose_batch != nullptr) {
    compose_batch(t1, t2, out, J1, J2);
    return;
  }
  // In place, as inverse_many.
  for (std::size_t i = 0; i < t1.size(); ++i)
    ::new (static_cast<void*>(&out[i]))
        PoseResult(compose(t1[i], t2[i], J1.empty() ? nullptr : &J1[i], J2.empty() ? nullptr : &J2[i]));
}

namespace {
constexpr double kUnitRoundoff = 0x1p-53;
double lock_growth(double cos_pitch, int power) { return std::pow(cos_pitch, -power); }
}  // namespace

double AccuracyClaim::rotation_tolerance(double cos_pitch) const {
  return rotation_ulps * kUnitRoundoff * lock_growth(cos_pitch, rotation_lock_power);
}

double AccuracyClaim::jacobian_tolerance(double cos_pitch) const {
  return jacobian_ulps * kUnitRoundoff * lock_growth(cos_pitch, jacobian_lock_power);
}

std::string_view to_string(Status status) {
  switch (status) {
    case Status::ok:
      return "ok";
    case Status::singular:
      return "singular";
    case Status::invalid_input:
      return "invalid_input";
  }
  return "unknown";
}

}  // namespace ominus
