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

struct Property {
  std::string_view name;
  std::string_view claim;                     // the statement, for people
  void (*body)(const Subject&);               // draws with *gen, asserts with RC_ASSERT
  std::vector<std::string_view> must_reject;  // mutant names
};

std::span<const Property> properties();

}  // namespace ominus::props
