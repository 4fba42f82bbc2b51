// The errata of the seed found by the suite, and how reports/errata.md tells them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "report/accuracy.hpp"
#include "check.hpp"

namespace ominus::verify {

struct Erratum {
  const char* equation;
  const char* entry;
  int row, column;  // in J(-)
  const char* printed;
  const char* correct;
  const char* derivation;
  const char* mutant;                             // the printed form, kept as a mutant
  double (*predicted_difference)(const Pose& t);  // printed - correct, exactly
};

const std::vector<Erratum>& errata();

// A run of one property on one mutant, as the report made it.
struct MutantRun {
  const props::Property* property;
  const props::Subject* mutant;
  props::CheckOutcome outcome;
};

std::string errata_markdown(const OracleSample& generic, std::uint64_t seed, const std::vector<MutantRun>& runs);

// The one-table summary for report.md.
std::string errata_summary();

}  // namespace ominus::verify
