// The catalogue of properties.  Each is a claim about (-) and (+) that must hold
// for every subject; properties_test.cpp runs each on every registered
// implementation, mutants_rejected_test.cpp shows each failing on the mutants
// it lists.
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include "subject.hpp"

namespace ominus::props {

// What a property judges of its subject.  A subject without a Jacobian
// (Subject::has_jacobian false: a value-only peer) gets the `inverse`
// properties with their Jacobian assertions skipped, and none of the
// `jacobian` ones; `compose` properties judge the library's (+), which every
// subject shares, so they say nothing about a peer.
enum class Judges { inverse, jacobian, compose };

struct Property {
  std::string_view name;
  std::string_view claim;                     // the statement, for people
  void (*body)(const Subject&);               // draws with *gen, asserts with RC_ASSERT
  std::vector<std::string_view> must_reject;  // mutant names
  Judges judges = Judges::inverse;
};

std::span<const Property> properties();

}  // namespace ominus::props
