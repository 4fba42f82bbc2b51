// Mutation analysis: the property catalogue against each mutant.  A mutant is
// killed when some property fails on it; a survivor is equivalent when it
// returns exactly what the original returns on every sampled pose (and, for
// a subject with its own (+), on every sampled pair).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "check.hpp"

namespace ominus::props {

struct MutantVerdict {
  const Subject* mutant = nullptr;
  bool killed = false;
  std::vector<std::string> killed_by;  // every property that failed on it
  CheckOutcome outcome;                // the first failing property's outcome (counterexample)
  bool equivalent = false;
};

struct MutationScore {
  int killed = 0, equivalent = 0, survived = 0;
};
MutationScore score(const std::vector<MutantVerdict>& verdicts);

struct MutationOptions {
  std::uint64_t seed = 1;
  // false: each mutant stops at the first property that kills it.
  bool every_property = true;
  // false: a failure is enough, its counterexample is left unshrunk.
  bool shrink = true;
  // Only the properties that judge this (e.g. Judges::compose for mutants of
  // (+), which no other property sees); null: the whole catalogue.
  bool (*selects)(const Property&) = nullptr;
  // Cases per property, otherwise RC_PARAMS's max_success.
  std::optional<int> cases = std::nullopt;
};

// How analytic's (+) mutation set (analytic_compose_mutants()) is run, by its
// test, the report and the gate: against the properties that judge (+), the
// only ones a mutant of (+) changes, each mutant up to the first that kills
// it, on 25 cases a property (about 3 s for the set).
MutationOptions compose_mutation_options(std::uint64_t seed);

// `original` is the subject the mutants were made from.
std::vector<MutantVerdict> mutation_analysis(const std::vector<Subject>& mutants, const Subject& original,
                                             const MutationOptions& options);
inline std::vector<MutantVerdict> mutation_analysis(const std::vector<Subject>& mutants, const Subject& original,
                                                    std::uint64_t seed, bool every_property = true,
                                                    bool shrink = true) {
  return mutation_analysis(mutants, original, {.seed = seed, .every_property = every_property, .shrink = shrink});
}

}  // namespace ominus::props
