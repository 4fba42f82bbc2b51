// The `ominus` command-line tool.
#include <CLI/CLI.hpp>
#include <iostream>

#include "eval.hpp"
#include "gate.hpp"
#include "ominus/implementation.hpp"
#include "report.hpp"
#include "sweep.hpp"
#ifdef OMINUS_WITH_PEERS
#include "peers_report.hpp"
#endif

int main(int argc, char** argv) {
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
  ominus::cli::EvalOptions options;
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
  ominus::cli::ReportOptions report_options;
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
      "  against the baseline's ratios.  Writes gate.md and the reports.  Exit 1 on a regression or a failed\n"
      "  check, 2 when it cannot compare.");
  ominus::cli::GateOptions gate_options;
  std::uint64_t gate_fresh_seed = 0;
  gate->add_option("--out", gate_options.report.directory, "Directory for the reports")->capture_default_str();
  gate->add_option("--seed", gate_options.report.fixed_seed, "The fixed seed (the baseline's)")->capture_default_str();
  auto* gate_fresh =
      gate->add_option("--fresh-seed", gate_fresh_seed, "The second seed (default: drawn at random, printed)");
  gate->add_option("--samples", gate_options.report.accuracy_samples,
                   "Poses in the accuracy sample (at most the baseline's)")
      ->capture_default_str();
  gate->add_option("--baseline", gate_options.baseline, "Directory of accuracy.csv and speed.csv")
      ->capture_default_str();
  gate->add_option("--bench", gate_options.bench_json, "Google Benchmark JSON of this run (ominus_bench)");
  gate->add_option("--baseline-runs", gate_options.baseline_runs,
                   "With --update-baseline: more runs' JSON; each ratio's baseline is its highest over all runs");
  gate->add_option("--speed-tolerance", gate_options.speed_tolerance, "Allowed growth of a time ratio (0.1 = 10 %)")
      ->capture_default_str();
  gate->add_flag("--update-baseline", gate_options.update_baseline, "Record this run as the baseline");
  gate->add_flag("!--no-mutation", gate_options.report.mutation_analysis, "Skip the analytic mutation analysis");
  gate->add_option("--inject", gate_options.inject,
                   "implementation=mutant: check a mutant (props/mutants.cpp) in its place, to see the gate fail");

  ominus::cli::add_sweep_subcommand(app);  // runs within the parse
#ifdef OMINUS_WITH_PEERS
  ominus::cli::add_peers_command(app);  // `ominus peers`, when peers are built
#endif

  CLI11_PARSE(app, argc, argv);

  if (gate->parsed()) {
    if (gate_fresh->count() > 0) gate_options.report.fresh_seed = gate_fresh_seed;
    return ominus::cli::gate(gate_options);
  }

  if (report->parsed()) {
    if (fresh->count() > 0) report_options.fresh_seed = fresh_seed;
    return ominus::cli::report(report_options);
  }

  if (list->parsed()) {
    for (const ominus::Implementation* impl : ominus::registry()) {
      std::cout << impl->name;
      if (verbose) std::cout << '\t' << impl->summary;
      std::cout << '\n';
    }
    return 0;
  }
  options.operation = operation == "compose" ? ominus::cli::Operation::compose : ominus::cli::Operation::inverse;
  return ominus::cli::eval(std::cin, std::cout, std::cerr, options);
}
