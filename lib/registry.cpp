#include <algorithm>
#include <array>
#include <cmath>
#include <new>
#include <type_traits>

#include "ominus/implementation.hpp"

namespace ominus::impl {
#define OMINUS_IMPLEMENTATION(name) extern const Implementation name;
#include "implementations.list"
#include "extra_implementations.list"
#undef OMINUS_IMPLEMENTATION
}  // namespace ominus::impl

namespace ominus {
namespace {
constexpr std::array kRegistry = {
#define OMINUS_IMPLEMENTATION(name) &impl::name,
#include "implementations.list"
#include "extra_implementations.list"
#undef OMINUS_IMPLEMENTATION
};
// The in-tree ones come first.
constexpr std::size_t kInTree = std::size({
#define OMINUS_IMPLEMENTATION(name) &impl::name,
#include "implementations.list"
#undef OMINUS_IMPLEMENTATION
});
}  // namespace

std::span<const Implementation* const> registry() { return kRegistry; }
std::span<const Implementation* const> in_tree_registry() { return std::span(kRegistry).first(kInTree); }

const Implementation* find_implementation(std::string_view name) {
  const auto it =
      std::find_if(kRegistry.begin(), kRegistry.end(), [&](const Implementation* i) { return i->name == name; });
  return it == kRegistry.end() ? nullptr : *it;
}

void Implementation::inverse_many(std::span<const Pose> poses, std::span<PoseResult> out,
                                  std::span<Jacobian> J_inv_t) const {
  if (inverse_batch != nullptr) {
    inverse_batch(poses, out, J_inv_t);
    return;
  }
  const bool with_jacobian = !J_inv_t.empty();
  // Constructed in place from the returned value, so that the implementation
  // writes its result straight into out[i].  An assignment would copy it from
  // a temporary just written, double by double, with paired loads, which
  // cannot be forwarded from those stores: a stall per pose, worth ~10% of
  // analytic's time.  (PoseResult is trivially destructible.)
  static_assert(std::is_trivially_destructible_v<PoseResult>);
  for (std::size_t i = 0; i < poses.size(); ++i)
    ::new (static_cast<void*>(&out[i])) PoseResult(inverse(poses[i], with_jacobian ? &J_inv_t[i] : nullptr));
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
