#include "subcommands/sequence_option.hpp"

#include <CLI/CLI.hpp>

namespace ominus::cli {

std::string sequence_name_error(const std::string& name) {
  return parse_sequence(name) ? std::string() : "not an Euler-angle sequence: " + name;
}

void add_sequences_option(CLI::App& command, std::vector<std::string>& names) {
  command
      .add_option("--sequence", names,
                  "Judge only in these Euler-angle sequences (repeat, or a comma list; default: every sequence each\n"
                  "  implementation declares)")
      ->delimiter(',')
      ->check(sequence_name_error);
}

std::vector<Sequence> sequences_named(const std::vector<std::string>& names) {
  std::vector<Sequence> sequences;
  for (const std::string& name : names) sequences.push_back(*parse_sequence(name));
  return sequences;
}

}  // namespace ominus::cli
