// What a property is run on: an inverse and the compose it is checked with.
// Registered implementations pair with the library's compose; mutants
// (mutants.hpp) break one or the other on purpose.
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include "ominus/implementation.hpp"

namespace ominus::props {

using ComposeFunction = PoseResult (*)(const Pose& t1, const Pose& t2, Jacobian* J_compose_t1, Jacobian* J_compose_t2);

struct Subject {
  std::string_view name;
  InverseFunction inverse;
  ComposeFunction compose;
};

// One subject per registered implementation, in registry order.
std::vector<Subject> registered_subjects();

// Deliberately wrong subjects: every property must reject the ones it lists.
std::span<const Subject> mutants();
const Subject* find_mutant(std::string_view name);

}  // namespace ominus::props
