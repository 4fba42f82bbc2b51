// `ominus check`: one property, one implementation, one seed: the replay of a
// failure the gate printed (verify/gate/replay.hpp).
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "gate/replay.hpp"
#include "subcommands/sequence_option.hpp"
#include "subcommands/subcommands.hpp"

namespace ominus::cli {

void add_check_subcommand(CLI::App& app) {
  auto* command = app.add_subcommand(
      "check",
      "Run one property on one implementation with one seed and print the result (the shrunk counterexample\n"
      "  on failure): the replay command that `gate` prints for each failure.  Exit 0 holds, 1 fails, 2 bad option.");
  auto options = std::make_shared<verify::ReplayOptions>();
  command->add_option("--property", options->property, "Property name (see report.md)")->required();
  command->add_option("--impl", options->implementation, "Implementation")->required();
  command->add_option("--seed", options->seed, "RapidCheck seed")->capture_default_str();
  auto sequence = std::make_shared<std::string>();
  command
      ->add_option("--sequence", *sequence,
                   "In this Euler-angle sequence, one the implementation declares (default: its own)")
      ->check(sequence_name_error);
  command->add_option("--inject", options->inject, "implementation=mutant, as for gate");
  command->callback([options, sequence] {
    if (!sequence->empty()) options->sequence = *parse_sequence(*sequence);
    throw CLI::RuntimeError(verify::replay(*options, std::cout, std::cerr));
  });
}

}  // namespace ominus::cli
