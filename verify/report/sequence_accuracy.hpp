// Accuracy in every Euler-angle sequence (docs/design.md §12.9): for each
// implementation that declares more than one, its (-)t and (+) in each
// sequence against the oracle in that sequence, per decade of the distance to
// that sequence's lock, on poses drawn toward it.  The part of
// reports/accuracy.md after the 'xyz' tables.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "report/accuracy.hpp"
#include "report/compose_accuracy.hpp"

namespace ominus::verify {

struct SequenceAccuracy {
  std::string subject;         // "analytic_in_ZYZ", or the name of one judged in its own sequence
  std::string implementation;  // "analytic"
  Sequence sequence;
  AccuracyByDecade inverse;
  ComposeAccuracyByDecade compose;                                  // empty without its own (+)
  std::map<int, int, std::greater<>> inverse_cases, compose_cases;  // poses and pairs per decade
};

// `count` poses and `count` pairs in each subject's sequence, from the
// generators of that sequence with the seed; `implementation` is the name the
// subject judges ("analytic" for "analytic_in_ZYZ").
std::vector<SequenceAccuracy> measure_sequences(const std::vector<props::Subject>& subjects, std::size_t count,
                                                std::uint64_t seed);

std::string sequence_accuracy_markdown(const std::vector<SequenceAccuracy>& measured, std::size_t count,
                                       std::uint64_t seed);

}  // namespace ominus::verify
