#include "gate/gate.hpp"

#include <algorithm>
#include <iostream>

#include "gate/baseline.hpp"
#include "gate/gate_inputs.hpp"
#include "gate/gate_junit.hpp"
#include "gate/gate_markdown.hpp"
#include "gate/judge.hpp"
#include "io/output_file.hpp"

namespace ominus::verify {
namespace {

// --update-baseline: this run's accuracy, ratios (each the highest over the
// runs given) and counts as reports/baseline's files.
void record_baseline(const GateOptions& options, const GateInputs& inputs, const AccuracyTable& accuracy) {
  write_accuracy_csv(options.baseline / "accuracy.csv", accuracy, options.report.accuracy_samples,
                     options.report.fixed_seed);
  if (options.bench_json) {
    std::map<BenchKey, double> highest = inputs.speed;
    for (const std::filesystem::path& file : options.baseline_runs)
      for (const auto& [key, ratio] : paired_ratios(file))
        if (highest.count(key)) highest[key] = std::max(highest[key], ratio);
    write_speed_csv(options.baseline / "speed.csv", {inputs.cpu, highest, 1 + options.baseline_runs.size()});
  }
  if (options.instructions_csv) write_instructions_csv(options.baseline / "instructions.csv", inputs.instructions);
  std::cerr << "ominus gate: wrote the baseline in " << options.baseline.string() << "\n";
}

}  // namespace

int gate(const GateOptions& options) {
  GateInputs inputs;
  try {
    inputs = load_gate_inputs(options);
  } catch (const std::exception& e) {
    std::cerr << "ominus gate: " << e.what() << "\n";
    return 2;
  }
  ReportOptions report_options = options.report;
  report_options.subjects = inputs.subjects;
  report_options.sequence_subjects = inputs.sequence_subjects;
  const ReportRun run = run_checks(report_options);
  const AccuracyTable accuracy = measured_accuracy(run);
  const Judgement judgement = judge(run, accuracy, inputs, options);
  const bool pass = judgement.regressions() == 0 && run.pass();
  try {
    if (options.update_baseline) record_baseline(options, inputs, accuracy);
    write_output_file(report_options.directory / "gate.md", gate_markdown(run, accuracy, inputs, options, judgement));
    write_reports(run, report_options, {gate_summary(judgement), inputs.throughput});
    if (options.junit)
      write_junit(*options.junit, "ominus.gate", gate_junit_suites(run, accuracy, inputs, options, judgement));
  } catch (const OutputError& e) {
    std::cerr << "ominus gate: " << e.what() << "\n";
    return 2;
  }
  std::cerr << "ominus gate: " << judgement.regressions() << " regression(s), "
            << judgement.count(Finding::Kind::not_judged) << " not judged; wrote gate.md; verdict "
            << (pass ? "PASS" : "FAIL") << "\n";
  return pass ? 0 : 1;
}

}  // namespace ominus::verify
