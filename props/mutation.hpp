// Mutation analysis: the whole property catalogue against each mutant.  A
// mutant is killed when some property fails on it; a survivor is equivalent
// when it returns exactly what the original returns on every sampled pose.
#pragma once

#include <cstdint>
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

// `original` is the subject the mutants were made from.  With
// `every_property` false, each mutant stops at the first property that kills it.
// `shrink` false: a failure is enough, its counterexample is left unshrunk.
std::vector<MutantVerdict> mutation_analysis(const std::vector<Subject>& mutants, const Subject& original,
                                             std::uint64_t seed, bool every_property = true, bool shrink = true);

}  // namespace ominus::props
