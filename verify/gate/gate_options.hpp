// What `ominus gate` is asked to do (the CLI's options, gate.hpp's input).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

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

}  // namespace ominus::verify
