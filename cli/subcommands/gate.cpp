// `ominus gate`: the regression gate (verify/gate/gate.hpp).
#include <CLI/CLI.hpp>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>

#include "gate/gate.hpp"
#include "subcommands/sequence_option.hpp"
#include "subcommands/subcommands.hpp"

namespace ominus::cli {

void add_gate_subcommand(CLI::App& app, std::string program) {
  auto* command = app.add_subcommand(
      "gate",
      "The regression gate: the checks of `report`, then accuracy per implementation and decade of distance\n"
      "  to lock against the committed baseline, and speed (time ratios of the paired benchmarks, paired/*)\n"
      "  against the baseline's ratios, and instructions per pose (--instructions, counted under valgrind)\n"
      "  against the baseline's counts.  Writes gate.md and the reports (and JUnit XML with --junit).\n"
      "  Exit status: 0 pass; 1 a regression or a failed check; 2 it could not run (bad or missing\n"
      "  baseline, unknown implementation, bad option, a file it could not write).");
  auto options = std::make_shared<verify::GateOptions>();
  auto fresh_seed = std::make_shared<std::uint64_t>(0);
  command->add_option("--out", options->report.directory, "Directory for the reports")->capture_default_str();
  command->add_option("--seed", options->report.fixed_seed, "The fixed seed (the baseline's)")->capture_default_str();
  auto* fresh = command->add_option("--fresh-seed", *fresh_seed, "The second seed (default: drawn at random, printed)");
  command
      ->add_option("--samples", options->report.accuracy_samples,
                   "Poses in the accuracy sample (at most the baseline's)")
      ->capture_default_str();
  command->add_option("--baseline", options->baseline, "Directory of accuracy.csv, speed.csv and instructions.csv")
      ->capture_default_str();
  command->add_option("--bench", options->bench_json, "Google Benchmark JSON of this run (ominus_bench)");
  command->add_option("--baseline-runs", options->baseline_runs,
                      "With --update-baseline: more runs' JSON; each ratio's baseline is its highest over all runs");
  command->add_option("--speed-tolerance", options->speed_tolerance, "Allowed growth of a time ratio (0.1 = 10 %)")
      ->capture_default_str();
  command->add_option("--instructions", options->instructions_csv,
                      "Instructions per pose of this run (bench/instruction_counts.sh), against instructions.csv");
  command
      ->add_option("--instruction-tolerance", options->instruction_tolerance,
                   "Allowed growth of a count per pose (0.02 = 2 %)")
      ->capture_default_str();
  command->add_flag("--update-baseline", options->update_baseline, "Record this run as the baseline");
  command->add_flag("!--no-mutation", options->report.mutation_analysis,
                    "Skip the mutation analysis of analytic's (-) and (+)");
  command->add_option("--inject", options->inject,
                      "implementation=mutant: check a mutant (props/mutants.cpp) in its place, to see the gate fail");
  command
      ->add_option("--impl", options->implementations,
                   "Only these implementations (repeat, or a comma list; default: all registered)")
      ->delimiter(',');
  command->add_option("--junit", options->junit, "Also write every check as JUnit XML to this file");
  auto sequences = std::make_shared<std::vector<std::string>>();
  add_sequences_option(*command, *sequences);
  options->program = std::move(program);
  command->callback([options, fresh_seed, fresh, sequences] {
    if (fresh->count() > 0) options->report.fresh_seed = *fresh_seed;
    options->report.sequences = sequences_named(*sequences);
    throw CLI::RuntimeError(verify::gate(*options));
  });
}

}  // namespace ominus::cli
