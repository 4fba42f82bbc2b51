// The gate's second step: a run of the checks and the loaded inputs turned
// into findings -- regressions, improvements, measurements without a
// baseline, and what this run cannot judge, with the reason.
#pragma once

#include <string>
#include <vector>

#include "gate/baseline.hpp"
#include "gate/gate_inputs.hpp"
#include "gate/gate_options.hpp"
#include "report/report.hpp"

namespace ominus::verify {

struct Judgement {
  std::vector<Finding> findings;
  // Why none of this run's speed ratios / instruction counts is judged
  // (comparability.hpp); empty when they are, or were not measured.
  std::string speed_not_judged, instructions_not_judged;

  int count(Finding::Kind kind) const;
  int regressions() const { return count(Finding::Kind::regression); }
};

// Accuracy per (implementation, decade) of (-)t and of (+), as the baseline keeps it.
AccuracyTable measured_accuracy(const ReportRun& run);

Judgement judge(const ReportRun& run, const AccuracyTable& accuracy, const GateInputs& inputs,
                const GateOptions& options);

// One regression per mutation set of the run with a surviving mutant, the
// set's name its subject (its JUnit case), the survivors named.
std::vector<Finding> mutation_findings(const ReportRun& run);

// The command that replays a property on a subject with a seed, as the gate prints it.
std::string replay_line(const GateOptions& options, const PropertyRun& run, std::uint64_t seed);

}  // namespace ominus::verify
