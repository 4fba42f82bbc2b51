// The command line of `ominus` (and of a consumer's tool, ominus_add_tool):
// options parsed here, all the work done by ominus::verify.
#include "ominus/tool.hpp"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "gate/gate.hpp"
#include "gate/replay.hpp"
#include "io/eval.hpp"
#include "ominus/implementation.hpp"
#include "report/report.hpp"
#include "sweep/approaches.hpp"
#include "sweep/sweep.hpp"

namespace ominus::cli {
namespace {

// `sweep` runs within the parse and ends it with its exit status
// (CLI::RuntimeError, which CLI11_PARSE returns).
void add_sweep_subcommand(CLI::App& app, std::span<const Implementation* const> sweepable) {
  std::string description =
      "Walk every implementation toward gimbal lock on a log grid of the distance 1 - |a_x| (= 1 - |sin theta| of\n"
      "  the pitch that tends to +-pi/2), from several families and directions of approach, both poles, each\n"
      "  point against the oracle.  Writes DIR/sweep.csv, DIR/sweep.md and (with gnuplot) DIR/sweep-jacobian.png,\n"
      "  sweep-norm.png, sweep-rotation.png.  Approaches:\n";
  for (const verify::Approach& a : verify::lock_approaches())
    description += "    " + std::string(a.info.name) + ": " + std::string(a.info.description) + "\n";
  description += "  Columns of sweep.csv:\n";
  for (const auto& [name, what] : verify::sweep_columns())
    if (!what.empty()) description += "    " + std::string(name) + ": " + std::string(what) + "\n";
  auto* command = app.add_subcommand("sweep", description);
  auto options = std::make_shared<verify::SweepOptions>();
  options->also_known.assign(sweepable.begin(), sweepable.end());
  command->add_option("--impl", options->implementations, "Implementations (repeat, or a comma list; default: all registered; `peers`: every peer, where built)")
      ->delimiter(',');
  command->add_option("--approach", options->approaches, "Families of approach (repeat, or a comma list; default: all)")
      ->delimiter(',');
  command->add_option("--from", options->from, "Grid start, a distance 1 - |a_x|")->capture_default_str();
  command->add_option("--to", options->to, "Grid end (doubles reach about 1e-33)")->capture_default_str();
  command->add_option("--points-per-decade", options->points_per_decade, "Grid points per decade of 1 - |a_x|")
      ->capture_default_str();
  command->add_option("--out", options->directory, "Directory for sweep.csv, sweep.md and the plots")
      ->capture_default_str();
  command->add_flag("--progress", options->progress, "Show progress on stderr (the default on a terminal)");
  command->add_flag("!--no-plots", options->plots, "Write the CSV only");
  command->add_option("--gnuplot", options->gnuplot, "The gnuplot program")->capture_default_str();
  command->add_option("--threads", options->threads, "Worker threads (0: one per hardware thread)")
      ->capture_default_str();
  command->callback([options] { throw CLI::RuntimeError(verify::sweep(*options, std::cout, std::cerr)); });
}


}  // namespace

int run(int argc, char** argv, const Extensions& extensions) {
  std::ios::sync_with_stdio(false);
  CLI::App app{"ominus: verification and benchmarks of 6-DOF pose inverse compounding and its Jacobian"};
  app.require_subcommand(1);

  auto* list = app.add_subcommand("list", "Print the registered implementations, one name a line");
  bool verbose = false;
  list->add_flag("-v,--verbose", verbose, "Also print each implementation's one-line summary");

  auto* eval = app.add_subcommand(
      "eval",
      "Read poses as CSV on stdin, write results as CSV on stdout.\n"
      "inverse: input columns x,y,z,psi,theta,phi; output adds x_inv..phi_inv, J11..J66 (with --jacobian),\n"
      "  status, cos_pitch.  compose: input x1..phi1,x2..phi2; output adds x3..phi3, J1_11..J1_66,\n"
      "  J2_11..J2_66, status.  Other input columns are passed through first.  Numbers have 17\n"
      "  significant digits; status is ok, singular (the Jacobian does not exist) or invalid_input.\n"
      "  A bad line is reported on stderr with its number; the other lines are still processed and\n"
      "  the exit status is 1.");
  verify::EvalOptions options;
  std::string operation = "inverse";
  eval->add_option("--impl", options.implementation,
                   "Implementation (see `ominus list`), or `oracle` for the 113-bit reference values")
      ->required();
  eval->add_option("--op", operation, "Operation")->check(CLI::IsMember({"inverse", "compose"}))->capture_default_str();
  eval->add_flag("--jacobian", options.jacobian, "inverse: also write the Jacobian J11..J66, row-major");

  auto* report = app.add_subcommand(
      "report",
      "Run every property on every implementation (a fixed and a fresh seed) and on the mutants, measure\n"
      "  accuracy against the oracle, and write report.md and errata.md.  Exits 1 when a property fails or\n"
      "  a mutant survives.");
  verify::ReportOptions report_options;
  std::uint64_t fresh_seed = 0;
  report->add_option("--out", report_options.directory, "Directory for the reports")->capture_default_str();
  report->add_option("--seed", report_options.fixed_seed, "The fixed seed")->capture_default_str();
  auto* fresh = report->add_option("--fresh-seed", fresh_seed, "The second seed (default: drawn at random, printed)");
  report->add_option("--samples", report_options.accuracy_samples, "Poses in the accuracy sample")
      ->capture_default_str();

  auto* gate = app.add_subcommand(
      "gate",
      "The regression gate: the checks of `report`, then accuracy per implementation and decade of distance\n"
      "  to lock against the committed baseline, and speed (time ratios of the paired benchmarks, paired/*)\n"
      "  against the baseline's ratios, and instructions per pose (--instructions, counted under valgrind)\n"
      "  against the baseline's counts.  Writes gate.md and the reports (and JUnit XML with --junit).\n"
      "  Exit status: 0 pass; 1 a regression or a failed check; 2 it could not run (bad or missing\n"
      "  baseline, unknown implementation, bad option).");
  verify::GateOptions gate_options;
  std::uint64_t gate_fresh_seed = 0;
  gate->add_option("--out", gate_options.report.directory, "Directory for the reports")->capture_default_str();
  gate->add_option("--seed", gate_options.report.fixed_seed, "The fixed seed (the baseline's)")->capture_default_str();
  auto* gate_fresh =
      gate->add_option("--fresh-seed", gate_fresh_seed, "The second seed (default: drawn at random, printed)");
  gate->add_option("--samples", gate_options.report.accuracy_samples,
                   "Poses in the accuracy sample (at most the baseline's)")
      ->capture_default_str();
  gate->add_option("--baseline", gate_options.baseline, "Directory of accuracy.csv, speed.csv and instructions.csv")
      ->capture_default_str();
  gate->add_option("--bench", gate_options.bench_json, "Google Benchmark JSON of this run (ominus_bench)");
  gate->add_option("--baseline-runs", gate_options.baseline_runs,
                   "With --update-baseline: more runs' JSON; each ratio's baseline is its highest over all runs");
  gate->add_option("--speed-tolerance", gate_options.speed_tolerance, "Allowed growth of a time ratio (0.1 = 10 %)")
      ->capture_default_str();
  gate->add_option("--instructions", gate_options.instructions_csv,
                   "Instructions per pose of this run (bench/instruction_counts.sh), against instructions.csv");
  gate->add_option("--instruction-tolerance", gate_options.instruction_tolerance,
                   "Allowed growth of a count per pose (0.02 = 2 %)")
      ->capture_default_str();
  gate->add_flag("--update-baseline", gate_options.update_baseline, "Record this run as the baseline");
  gate->add_flag("!--no-mutation", gate_options.report.mutation_analysis, "Skip the mutation analysis of analytic's (-) and (+)");
  gate->add_option("--inject", gate_options.inject,
                   "implementation=mutant: check a mutant (props/mutants.cpp) in its place, to see the gate fail");
  gate->add_option("--impl", gate_options.implementations,
                   "Only these implementations (repeat, or a comma list; default: all registered)")
      ->delimiter(',');
  gate->add_option("--junit", gate_options.junit, "Also write every check as JUnit XML to this file");
  gate_options.program = argc > 0 ? argv[0] : "ominus";

  auto* check = app.add_subcommand(
      "check",
      "Run one property on one implementation with one seed and print the result (the shrunk counterexample\n"
      "  on failure): the replay command that `gate` prints for each failure.  Exit 0 holds, 1 fails, 2 bad option.");
  verify::ReplayOptions replay_options;
  check->add_option("--property", replay_options.property, "Property name (see report.md)")->required();
  check->add_option("--impl", replay_options.implementation, "Implementation")->required();
  check->add_option("--seed", replay_options.seed, "RapidCheck seed")->capture_default_str();
  check->add_option("--inject", replay_options.inject, "implementation=mutant, as for gate");

  add_sweep_subcommand(app, extensions.sweepable);  // runs within the parse
  if (extensions.add_commands) extensions.add_commands(app);

  CLI11_PARSE(app, argc, argv);

  if (check->parsed()) return verify::replay(replay_options, std::cout, std::cerr);

  if (gate->parsed()) {
    if (gate_fresh->count() > 0) gate_options.report.fresh_seed = gate_fresh_seed;
    return verify::gate(gate_options);
  }

  if (report->parsed()) {
    if (fresh->count() > 0) report_options.fresh_seed = fresh_seed;
    return verify::report(report_options);
  }

  if (list->parsed()) {
    for (const ominus::Implementation* impl : registry()) {
      std::cout << impl->name;
      if (verbose) std::cout << '\t' << impl->summary;
      std::cout << '\n';
    }
    return 0;
  }
  options.operation = operation == "compose" ? verify::Operation::compose : verify::Operation::inverse;
  return verify::eval(std::cin, std::cout, std::cerr, options);
}

}  // namespace ominus::cli
