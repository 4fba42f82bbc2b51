#include "gate/judge.hpp"

#include <algorithm>

#include "gate/comparability.hpp"
#include "gate/replay.hpp"

namespace ominus::verify {
namespace {

std::vector<Finding> property_findings(const ReportRun& run, const GateOptions& options) {
  std::vector<Finding> findings;
  for (const PropertyRun& r : run.property_runs)
    for (const auto& [outcome, seed] : {std::pair{&r.fixed_seed, run.fixed_seed}, {&r.fresh_seed, run.fresh_seed}})
      if (!outcome->passed)
        findings.push_back({Finding::Kind::regression, outcome->id,
                            "property fails with seed " + std::to_string(seed) + " after " +
                                std::to_string(outcome->successes) + " cases; replay: `" +
                                replay_line(options, r, seed) + "`"});
  for (const MutantRun& r : run.mutant_runs)
    if (r.outcome.passed)
      findings.push_back({Finding::Kind::regression, r.outcome.id, "a mutant the property must reject survived"});
  const std::vector<Finding> survivors = mutation_findings(run);
  findings.insert(findings.end(), survivors.begin(), survivors.end());
  return findings;
}

// What moved on a machine where it cannot be judged: shown with the reason,
// neither a regression nor an improvement.
void mark_not_judged(std::vector<Finding>& findings, const std::string& why) {
  if (why.empty()) return;
  for (Finding& f : findings)
    if (f.kind == Finding::Kind::regression || f.kind == Finding::Kind::improvement)
      f.kind = Finding::Kind::not_judged, f.why_not_judged = why;
}

void append(std::vector<Finding>& to, const std::vector<Finding>& from) {
  to.insert(to.end(), from.begin(), from.end());
}

}  // namespace

int Judgement::count(Finding::Kind kind) const {
  return static_cast<int>(
      std::count_if(findings.begin(), findings.end(), [&](const Finding& f) { return f.kind == kind; }));
}

std::string replay_line(const GateOptions& options, const PropertyRun& r, std::uint64_t seed) {
  return replay_command(options.program, std::string(r.property->name), r.sequence ? r.implementation : r.subject,
                        options.inject, seed, r.sequence);
}

AccuracyTable measured_accuracy(const ReportRun& run) {
  AccuracyTable accuracy = accuracy_table(run.accuracy_by_decade);
  accuracy.merge(compose_accuracy_table(run.compose_by_decade));
  // Each (implementation, other sequence) as a row of its own: "analytic_in_ZYZ".
  for (const SequenceAccuracy& s : run.sequence_accuracy) {
    if (s.sequence == kXyz) continue;  // the column of an 'xyz' implementation: its rows are above
    const std::string& name = s.subject;
    accuracy.merge(accuracy_table({{name, s.inverse}}));
    if (!s.compose.empty()) accuracy.merge(compose_accuracy_table({{name, s.compose}}));
  }
  return accuracy;
}

std::vector<Finding> mutation_findings(const ReportRun& run) {
  std::vector<Finding> findings;
  for (const MutationSetRun& set : run.mutation_sets) {
    std::string survivors;
    for (const props::MutantVerdict& v : set.verdicts)
      if (!v.killed && !v.equivalent) survivors += (survivors.empty() ? "" : ", ") + v.mutant->name;
    if (!survivors.empty())
      findings.push_back({Finding::Kind::regression, set.name, "survived: " + survivors + " (mutation.md)"});
  }
  return findings;
}

Judgement judge(const ReportRun& run, const AccuracyTable& accuracy, const GateInputs& inputs,
                const GateOptions& options) {
  Judgement j;
  j.findings = property_findings(run, options);
  if (options.update_baseline) return j;  // this run is the baseline: nothing to compare with
  append(j.findings, compare_accuracy(inputs.accuracy_baseline, accuracy));
  if (options.bench_json) {
    j.speed_not_judged = why_speed_not_judged(inputs.speed_baseline, inputs.cpu);
    std::vector<Finding> speed = compare_speed(inputs.speed_baseline, inputs.speed, options.speed_tolerance);
    mark_not_judged(speed, j.speed_not_judged);
    append(j.findings, speed);
  }
  if (options.instructions_csv) {
    j.instructions_not_judged = why_instructions_not_judged(inputs.instruction_baseline, inputs.instructions);
    std::vector<Finding> counts =
        compare_instructions(inputs.instruction_baseline, inputs.instructions, options.instruction_tolerance);
    mark_not_judged(counts, j.instructions_not_judged);
    append(j.findings, counts);
  }
  return j;
}

}  // namespace ominus::verify
