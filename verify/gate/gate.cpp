#include "gate/gate.hpp"

#include <algorithm>
#include <map>
#include <iostream>
#include <sstream>

#include "gate/baseline.hpp"
#include "gate/bench_results.hpp"
#include "gate/junit.hpp"
#include "gate/replay.hpp"
#include "io/output_file.hpp"
#include "report/report_format.hpp"

namespace ominus::verify {
namespace {

std::string replay_line(const GateOptions& options, const PropertyRun& r, std::uint64_t seed) {
  return replay_command(options.program, std::string(r.property->name), r.subject, options.inject, seed);
}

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

// Every check as a JUnit test case: each property on each implementation and
// seed, each mutant a property must reject, each accuracy cell, each paired
// benchmark, each instruction count; the failures are the gate's regressions.
std::vector<JunitSuite> junit_suites(const ReportRun& run, const GateOptions& options, const AccuracyTable& accuracy,
                                     const std::map<BenchKey, double>& speed, const InstructionCounts& instructions,
                                     const std::vector<Finding>& findings) {
  const auto failure_of = [&](const std::string& subject) -> std::optional<JunitFailure> {
    std::optional<JunitFailure> failure;
    for (const Finding& f : findings)
      if (f.kind == Finding::Kind::regression && f.subject == subject) {
        if (!failure) failure = JunitFailure{f.what, ""};
        failure->details += f.what + "\n";
      }
    return failure;
  };
  JunitSuite properties{"properties", {}}, mutants{"mutants", {}}, cells{"accuracy", {}}, benchmarks{"speed", {}};
  for (const PropertyRun& r : run.property_runs)
    for (const auto& [outcome, seed] : {std::pair{&r.fixed_seed, run.fixed_seed}, {&r.fresh_seed, run.fresh_seed}}) {
      JunitCase c{std::string(r.property->name) + "__" + r.subject + " (seed " + std::to_string(seed) + ")", {}};
      if (!outcome->passed)
        c.failure = JunitFailure{std::string(r.property->claim) + ": fails after " +
                                     std::to_string(outcome->successes) + " cases",
                                 outcome->message + "\nReplay: " + replay_line(options, r, seed) + "\n"};
      properties.cases.push_back(std::move(c));
    }
  for (const MutantRun& r : run.mutant_runs) {
    JunitCase c{std::string(r.property->name) + " rejects " + r.mutant->name, {}};
    if (r.outcome.passed) c.failure = JunitFailure{"a mutant the property must reject survived", r.outcome.message};
    mutants.cases.push_back(std::move(c));
  }
  for (const auto& [key, record] : accuracy) {
    const std::string subject = decade_name(key.first, key.second);
    std::string name = subject;
    std::erase(name, '\\');
    cells.cases.push_back({name, failure_of(subject)});
  }
  for (const auto& [key, ratio] : speed) {
    const std::string subject = key.name + ", " + std::to_string(key.threads) + " thread(s)";
    benchmarks.cases.push_back({subject, failure_of(subject)});
  }
  JunitSuite counts{"instructions", {}};
  for (const auto& [key, count] : instructions.counts) {
    const std::string subject = instruction_subject(key.first, key.second);
    counts.cases.push_back({subject, failure_of(subject)});
  }
  std::vector<JunitSuite> suites = {properties, mutants, cells};
  if (!speed.empty()) suites.push_back(benchmarks);
  if (!counts.cases.empty()) suites.push_back(counts);
  JunitSuite mutation{"mutation", {}};
  for (const MutationSetRun& set : run.mutation_sets) mutation.cases.push_back({set.name, failure_of(set.name)});
  if (!mutation.cases.empty()) suites.push_back(mutation);  // the analytic mutation analysis ran
  return suites;
}

int count(const std::vector<Finding>& findings, Finding::Kind kind) {
  return static_cast<int>(std::count_if(findings.begin(), findings.end(), [&](const Finding& f) { return f.kind == kind; }));
}

void table(std::ostringstream& md, const std::string& title, const std::vector<Finding>& findings,
           Finding::Kind kind) {
  if (count(findings, kind) == 0) return;
  md << "### " << title << "\n\n| where | what |\n|---|---|\n";
  for (const Finding& f : findings)
    if (f.kind == kind) md << "| " << f.subject << " | " << f.what << " |\n";
  md << "\n";
}

// gate.md's line on the analytic mutation sets.
std::string mutation_summary(const ReportRun& run) {
  if (run.mutation_sets.empty()) return "- Mutation: not run (--no-mutation).\n";
  std::string line = "- Mutation: ";
  for (const MutationSetRun& set : run.mutation_sets) line += score_line(set) + "; ";
  return line + "a regression is a surviving mutant (mutation.md).\n";
}

// The gate's speed numbers: the paired benchmarks' median time ratios
// (versus_floor/* are for bench.md's targets, not judged).
std::map<BenchKey, double> paired_ratios(const std::filesystem::path& bench_json) {
  std::map<BenchKey, double> ratios = read_median(bench_json, "time_ratio");
  std::erase_if(ratios, [](const auto& entry) { return entry.first.name.rfind("paired/", 0) != 0; });
  return ratios;
}

}  // namespace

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

int gate(const GateOptions& options) {
  ReportOptions report_options = options.report;
  AccuracyBaseline accuracy_baseline;
  SpeedBaseline speed_baseline;
  InstructionCounts instructions, instruction_baseline;
  std::map<BenchKey, double> speed, throughput;  // the paired ratios; medians for the report
  try {
    report_options.subjects = select_subjects(options.implementations, options.inject);
    if (!options.update_baseline) {
      accuracy_baseline = read_accuracy_csv(options.baseline / "accuracy.csv");
      if (accuracy_baseline.seed != report_options.fixed_seed ||
          report_options.accuracy_samples > accuracy_baseline.samples)
        throw std::invalid_argument("the accuracy baseline holds " + std::to_string(accuracy_baseline.samples) +
                                    " poses of seed " + std::to_string(accuracy_baseline.seed) +
                                    ": run with --seed " + std::to_string(accuracy_baseline.seed) +
                                    " and at most that many --samples");
    }
    if (options.bench_json) {
      speed = paired_ratios(*options.bench_json);
      throughput = read_median_throughput(*options.bench_json);
      if (speed.empty())
        throw std::invalid_argument(options.bench_json->string() + ": no paired benchmark (paired/*, time_ratio)");
      if (!options.update_baseline) speed_baseline = read_speed_csv(options.baseline / "speed.csv");
    }
    if (options.instructions_csv) {
      instructions = read_instructions_csv(*options.instructions_csv);
      if (instructions.counts.empty())
        throw std::invalid_argument(options.instructions_csv->string() + ": no instruction counts");
      if (!options.update_baseline) instruction_baseline = read_instructions_csv(options.baseline / "instructions.csv");
    }
    if (!options.baseline_runs.empty() && !(options.update_baseline && options.bench_json))
      throw std::invalid_argument("--baseline-runs goes with --update-baseline and --bench");
    // Before minutes of checks: the directories the gate will write into.
    create_output_directory(report_options.directory);
    if (options.junit) create_output_directory(options.junit->parent_path());
    if (options.update_baseline) create_output_directory(options.baseline);
  } catch (const std::exception& e) {
    std::cerr << "ominus gate: " << e.what() << "\n";
    return 2;
  }

  const ReportRun run = run_checks(report_options);
  AccuracyTable accuracy = accuracy_table(run.accuracy_by_decade);
  accuracy.merge(compose_accuracy_table(run.compose_by_decade));

  if (options.update_baseline) try {
    write_accuracy_csv(options.baseline / "accuracy.csv", accuracy, report_options.accuracy_samples,
                       report_options.fixed_seed);
    if (options.bench_json) {
      std::map<BenchKey, double> highest = speed;
      for (const std::filesystem::path& file : options.baseline_runs)
        for (const auto& [key, ratio] : paired_ratios(file))
          if (highest.count(key)) highest[key] = std::max(highest[key], ratio);
      write_speed_csv(options.baseline / "speed.csv", {cpu_model(), highest, 1 + options.baseline_runs.size()});
    }
    if (options.instructions_csv) write_instructions_csv(options.baseline / "instructions.csv", instructions);
    std::cerr << "ominus gate: wrote the baseline in " << options.baseline.string() << "\n";
  } catch (const OutputError& e) {
    std::cerr << "ominus gate: " << e.what() << "\n";
    return 2;
  }

  std::vector<Finding> findings = property_findings(run, options);
  if (!options.update_baseline) {
    const std::vector<Finding> accuracy_findings = compare_accuracy(accuracy_baseline, accuracy);
    findings.insert(findings.end(), accuracy_findings.begin(), accuracy_findings.end());
  }
  const bool same_cpu = speed_baseline.cpu == cpu_model();
  if (options.bench_json && !options.update_baseline) {
    std::vector<Finding> speed_findings = compare_speed(speed_baseline, speed, options.speed_tolerance);
    // Ratios between implementations depend on the CPU: on another one they are shown, not judged.
    if (!same_cpu)
      for (Finding& f : speed_findings)
        if (f.kind == Finding::Kind::regression) f.kind = Finding::Kind::improvement, f.what += " (other CPU: not judged)";
    findings.insert(findings.end(), speed_findings.begin(), speed_findings.end());
  }
  const bool same_paths =
      instruction_baseline.cpu == instructions.cpu && instruction_baseline.simd_level == instructions.simd_level;
  if (options.instructions_csv && !options.update_baseline) {
    std::vector<Finding> count_findings =
        compare_instructions(instruction_baseline, instructions, options.instruction_tolerance);
    // Another CPU or SIMD level takes other code paths (glibc's, SLEEF's): shown, not judged.
    if (!same_paths)
      for (Finding& f : count_findings)
        if (f.kind == Finding::Kind::regression)
          f.kind = Finding::Kind::improvement, f.what += " (other CPU or SIMD level: not judged)";
    findings.insert(findings.end(), count_findings.begin(), count_findings.end());
  }

  const int regressions = count(findings, Finding::Kind::regression);
  const bool pass = regressions == 0;
  std::ostringstream md;
  md << "# Regression gate\n\n"
     << "Generated " << now_utc() << " by `ominus gate` on " << machine_description() << ".\n\n"
     << "**Verdict: " << (pass ? "PASS" : "FAIL") << "** - " << regressions << " regression(s).\n\n"
     << "- Properties: " << props::properties().size() << " on each of " << run.subjects.size()
     << " implementations, seeds " << run.fixed_seed << " (fixed) and " << run.fresh_seed
     << " (fresh); reference mutants rejected: " << run.mutants_rejected()
     << " of " << run.mutant_runs.size() << ".\n"
     << mutation_summary(run)
     << "- Accuracy: " << accuracy.size() << " (implementation, decade of 1 - |a_x|) cells from "
     << report_options.accuracy_samples << " mixed poses and as many pairs for (+) (cells \"NAME (+)\"), seed "
     << run.fixed_seed << ", against "
     << (options.update_baseline ? std::string("nothing (this run is the new baseline)")
                                 : (options.baseline / "accuracy.csv").string() + " (" +
                                       std::to_string(accuracy_baseline.samples) + " poses)")
     << "; a regression is an error above twice its baseline, or more non-finite or singular results.\n";
  if (options.bench_json)
    md << "- Speed: " << speed.size() << " benchmarks of " << options.bench_json->string()
       << " (paired/*: each implementation's batches alternating with the floor's, scalar or vector), each the median over repetitions of its time / its partner's; a regression is a "
          "ratio more than "
       << fixed(100 * options.speed_tolerance, 0) << " % above " << (options.baseline / "speed.csv").string()
       << (options.update_baseline ? ""
                                   : " (each ratio the highest of " + std::to_string(speed_baseline.runs) + " run(s))")
       << (same_cpu || options.update_baseline ? "" : " (measured on " + speed_baseline.cpu + ": not judged here)")
       << ".\n";
  else
    md << "- Speed: not checked (no benchmark results given).\n";
  if (options.instructions_csv)
    md << "- Instructions: " << instructions.counts.size() << " counts per pose of "
       << options.instructions_csv->string() << " ((-)t with J, (+) with J1 and J2, per implementation; "
       << instructions.tool << ", SIMD level " << instructions.simd_level
       << "), deterministic; a regression is a count more than " << fixed(100 * options.instruction_tolerance, 1)
       << " % above " << (options.baseline / "instructions.csv").string()
       << (same_paths || options.update_baseline ? ""
                                                 : " (counted on " + instruction_baseline.cpu + ", level " +
                                                       instruction_baseline.simd_level + ": not judged here)")
       << ".\n";
  for (const std::string& spec : options.inject) md << "- Injected on purpose: `" << spec << "`.\n";
  md << "\n";
  table(md, "Regressions", findings, Finding::Kind::regression);
  table(md, "Improvements (update the baseline to keep them)", findings, Finding::Kind::improvement);
  if (const int n = count(findings, Finding::Kind::unbaselined); n > 0)
    md << n << " measurement(s) have no baseline yet (new implementations, decades or benchmarks): "
       << "`ominus gate --update-baseline` records them.\n";

  std::ostringstream summary;
  summary << "**Regression gate: " << (pass ? "PASS" : "FAIL") << "** - " << regressions
          << " regression(s) against the baseline; details in [gate.md](gate.md).\n\n";
  try {
    write_output_file(report_options.directory / "gate.md", md.str());
    write_reports(run, report_options, {summary.str(), throughput});
    if (options.junit)
      write_junit(*options.junit, "ominus.gate", junit_suites(run, options, accuracy, speed, instructions, findings));
  } catch (const OutputError& e) {
    std::cerr << "ominus gate: " << e.what() << "\n";
    return 2;
  }
  std::cerr << "ominus gate: " << regressions << " regression(s); wrote gate.md; verdict "
            << (pass && run.pass() ? "PASS" : "FAIL") << "\n";
  return pass && run.pass() ? 0 : 1;
}

}  // namespace ominus::verify
