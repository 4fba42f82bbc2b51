// `ominus gate`: the regression gate.  Runs the checks of `ominus report`
// (every property with a fixed and a fresh seed, the mutants, analytic's (-)
// and (+) mutation sets, accuracy against the oracle), compares accuracy per
// implementation and decade of distance to gimbal lock with the committed
// baseline, compares speed -- time ratios of paired benchmarks, each
// implementation against a floor in one run -- with the baseline's, and
// instructions per pose counted under valgrind (deterministic: what wall
// clock on a shared machine cannot give), and writes gate.md beside the other
// reports.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "gate/baseline.hpp"
#include "report/report.hpp"

namespace ominus::verify {

struct GateOptions {
  ReportOptions report;
  std::filesystem::path baseline = "reports/baseline";
  std::optional<std::filesystem::path> bench_json;  // Google Benchmark JSON of this run; no speed check without
  // With update_baseline: more runs of the paired benchmarks.  Each ratio's
  // baseline is its highest over bench_json and these: on a machine whose
  // ratios have levels (what shares the core comes and goes), the upper level.
  std::vector<std::filesystem::path> baseline_runs;
  double speed_tolerance = 0.10;                     // a ratio may grow by this much
  // Instructions per pose of this run (bench/instruction_counts.sh); no count check without.
  std::optional<std::filesystem::path> instructions_csv;
  double instruction_tolerance = 0.02;  // a count per pose may grow by this much
  bool update_baseline = false;         // write this run as the new baseline instead of comparing
  // "implementation=mutant": run the checks on a mutant (props/mutants.cpp) in
  // place of the implementation, to show that the gate catches it.
  std::vector<std::string> inject;
  // Only these registered implementations (a consumer's, say); empty: all.
  std::vector<std::string> implementations;
  // JUnit XML of every check (gate/junit.hpp), for a CI system's test view.
  std::optional<std::filesystem::path> junit;
  // The tool's name as invoked, for the replay commands the gate prints.
  std::string program = "ominus";
};

// One regression per mutation set of the run with a surviving mutant, the
// set's name its subject (its JUnit case), the survivors named.
std::vector<Finding> mutation_findings(const ReportRun& run);

// Exit status: 0 when there is no regression and every check passes; 1 on a
// regression or a failed check; 2 when the gate could not run (a bad or
// missing baseline, an unknown implementation, a bad option) or could not
// write one of its files (the message names it).
int gate(const GateOptions& options);

}  // namespace ominus::verify
