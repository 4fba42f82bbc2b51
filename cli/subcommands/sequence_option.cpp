#include "subcommands/sequence_option.hpp"

namespace ominus::cli {

std::string sequence_name_error(const std::string& name) {
  return parse_sequence(name) ? std::string() : "not an Euler-angle sequence: " + name;
}

std::vector<Sequence> sequences_named(const std::vector<std::string>& names) {
  std::vector<Sequence> sequences;
  for (const std::string& name : names) sequences.push_back(*parse_sequence(name));
  return sequences;
}

}  // namespace ominus::cli
