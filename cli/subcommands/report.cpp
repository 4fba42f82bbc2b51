// `ominus report`: every property on every implementation, accuracy against
// the oracle, report.md and errata.md (verify/report/report.hpp).
#include <CLI/CLI.hpp>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "report/report.hpp"
#include "subcommands/sequence_option.hpp"
#include "subcommands/subcommands.hpp"

namespace ominus::cli {

void add_report_subcommand(CLI::App& app) {
  auto* command = app.add_subcommand(
      "report",
      "Run every property on every implementation (a fixed and a fresh seed) and on the mutants, measure\n"
      "  accuracy against the oracle, and write report.md and errata.md.  Exits 1 when a property fails or\n"
      "  a mutant survives.");
  auto options = std::make_shared<verify::ReportOptions>();
  auto fresh_seed = std::make_shared<std::uint64_t>(0);
  command->add_option("--out", options->directory, "Directory for the reports")->capture_default_str();
  command->add_option("--seed", options->fixed_seed, "The fixed seed")->capture_default_str();
  auto* fresh = command->add_option("--fresh-seed", *fresh_seed, "The second seed (default: drawn at random, printed)");
  command->add_option("--samples", options->accuracy_samples, "Poses in the accuracy sample")->capture_default_str();
  auto sequences = std::make_shared<std::vector<std::string>>();
  add_sequences_option(*command, *sequences);
  command->callback([options, fresh_seed, fresh, sequences] {
    if (fresh->count() > 0) options->fresh_seed = *fresh_seed;
    options->sequences = sequences_named(*sequences);
    throw CLI::RuntimeError(verify::report(*options));
  });
}

}  // namespace ominus::cli
