#include "gate/gate_junit.hpp"

#include <string>
#include <tuple>

namespace ominus::verify {
namespace {

// A check's verdict from the findings about its subject: failed on a
// regression, skipped when it was not judged (a whole suite's reason, or the
// finding's own).
JunitCase check_case(const std::string& name, const std::string& subject, const Judgement& judgement,
                     const std::string& suite_not_judged = {}) {
  JunitCase c{name, {}, {}};
  for (const Finding& f : judgement.findings) {
    if (f.subject != subject) continue;
    if (f.kind == Finding::Kind::regression) {
      if (!c.failure) c.failure = JunitFailure{f.what, ""};
      c.failure->details += f.what + "\n";
    } else if (f.kind == Finding::Kind::not_judged && !c.skipped) {
      c.skipped = f.why_not_judged;
    }
  }
  if (!c.failure && !c.skipped && !suite_not_judged.empty()) c.skipped = suite_not_judged;
  return c;
}

}  // namespace

std::vector<JunitSuite> gate_junit_suites(const ReportRun& run, const AccuracyTable& accuracy,
                                          const GateInputs& inputs, const GateOptions& options,
                                          const Judgement& judgement) {
  JunitSuite properties{"properties", {}}, mutants{"mutants", {}}, cells{"accuracy", {}}, benchmarks{"speed", {}};
  properties.properties = {{"fixed_seed", std::to_string(run.fixed_seed)},
                           {"fresh_seed", std::to_string(run.fresh_seed)}};
  for (const PropertyRun& r : run.property_runs)
    for (const auto& [outcome, seed, which] : {std::tuple{&r.fixed_seed, run.fixed_seed, "fixed seed"},
                                               std::tuple{&r.fresh_seed, run.fresh_seed, "fresh seed"}}) {
      JunitCase c{std::string(r.property->name) + "__" + r.subject + " (" + which + ")", {}, {}};
      if (!outcome->passed)
        c.failure = JunitFailure{std::string(r.property->claim) + ": fails with seed " + std::to_string(seed) +
                                     " after " + std::to_string(outcome->successes) + " cases",
                                 outcome->message + "\nSeed: " + std::to_string(seed) +
                                     "\nReplay: " + replay_line(options, r, seed) + "\n"};
      properties.cases.push_back(std::move(c));
    }
  for (const MutantRun& r : run.mutant_runs) {
    JunitCase c{std::string(r.property->name) + " rejects " + r.mutant->name, {}, {}};
    if (r.outcome.passed) c.failure = JunitFailure{"a mutant the property must reject survived", r.outcome.message};
    mutants.cases.push_back(std::move(c));
  }
  for (const auto& [key, record] : accuracy) {
    const std::string subject = decade_name(key.first, key.second);
    std::string name = subject;
    std::erase(name, '\\');
    cells.cases.push_back(check_case(name, subject, judgement));
  }
  for (const auto& [key, ratio] : inputs.speed) {
    const std::string subject = key.name + ", " + std::to_string(key.threads) + " thread(s)";
    benchmarks.cases.push_back(check_case(subject, subject, judgement, judgement.speed_not_judged));
  }
  JunitSuite counts{"instructions", {}};
  for (const auto& [key, count] : inputs.instructions.counts) {
    const std::string subject = instruction_subject(key.first, key.second);
    counts.cases.push_back(check_case(subject, subject, judgement, judgement.instructions_not_judged));
  }
  std::vector<JunitSuite> suites = {properties, mutants, cells};
  if (!benchmarks.cases.empty()) suites.push_back(benchmarks);
  if (!counts.cases.empty()) suites.push_back(counts);
  JunitSuite mutation{"mutation", {}};
  for (const MutationSetRun& set : run.mutation_sets) mutation.cases.push_back(check_case(set.name, set.name, judgement));
  if (!mutation.cases.empty()) suites.push_back(mutation);  // the analytic mutation analysis ran
  return suites;
}

}  // namespace ominus::verify
