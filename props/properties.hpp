// The catalogue of properties.  Each is a claim about (-) and (+) that must hold
// for every subject; properties_test.cpp runs each on every registered
// implementation, mutants_rejected_test.cpp shows each failing on the mutants
// it lists.
#pragma once

#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "subject.hpp"

namespace ominus::props {

// What a property judges of its subject.  A subject without a Jacobian
// (Subject::has_jacobian false: value-only code) gets the `inverse`
// properties with their Jacobian assertions skipped, and none of the
// `jacobian` ones; `compose` properties judge the subject's own (+), under its
// own claim for (+): they run exactly on the subjects that provide one;
// `compose_jacobian` ones judge its J1(+) and J2(+) too (with its (-) and J(-)),
// on those that also have a Jacobian.  applies() is that rule, for every runner.
enum class Judges { inverse, jacobian, compose, compose_jacobian };

struct Property {
  std::string_view name;
  std::string_view claim;                     // the statement, for people
  void (*body)(const Subject&);               // draws with *gen, asserts with RC_ASSERT
  std::vector<std::string_view> must_reject;  // mutant names
  Judges judges = Judges::inverse;
};

std::span<const Property> properties();

// Whether it judges the subject's own (+) (Judges::compose or compose_jacobian).
inline bool judges_compose(const Property& property) {
  return property.judges == Judges::compose || property.judges == Judges::compose_jacobian;
}

// Why the property says nothing about the subject, or nullopt when it does:
// the one rule of which properties a subject gets (ctest, `ominus report`,
// `ominus gate`, `ominus peers`, a consumer's checks).
std::optional<std::string_view> not_applicable(const Property& property, const Subject& subject);
inline bool applies(const Property& property, const Subject& subject) { return !not_applicable(property, subject); }

}  // namespace ominus::props
