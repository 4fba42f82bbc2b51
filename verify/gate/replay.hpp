// Which subjects a gate run checks (the registered ones, or some of them,
// with mutants injected in place of some), and the replay of one property on
// one of them with one seed: the command every failure of the gate names.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "subject.hpp"

namespace ominus::verify {

// The registered subjects named in `only` (all when empty), with the mutants
// of `inject` ("implementation=mutant", props/mutants.cpp) in place of the
// implementations they name, keeping the implementation's name so that the
// baseline's rows apply.  Throws std::invalid_argument for an unknown name.
std::vector<props::Subject> select_subjects(const std::vector<std::string>& only,
                                            const std::vector<std::string>& inject);

struct ReplayOptions {
  std::string property;
  std::string implementation;
  std::optional<Sequence> sequence;  // one the implementation declares; default its own
  std::vector<std::string> inject;   // as for the gate
  std::uint64_t seed = 1;
};

// Runs the property on the subject with the seed, printing RapidCheck's
// account (the shrunk counterexample on failure).  0: it holds; 1: it fails;
// 2: an unknown property or implementation.
int replay(const ReplayOptions& options, std::ostream& out, std::ostream& errors);

// The command line that replays it with `program` (the tool that ran the gate).
std::string replay_command(const std::string& program, const std::string& property, const std::string& implementation,
                           const std::vector<std::string>& inject, std::uint64_t seed,
                           std::optional<Sequence> sequence = std::nullopt);

// The implementations named in `only` (all registered when empty) in each of
// their other sequences.
std::vector<props::Subject> select_sequence_subjects(const std::vector<std::string>& only);

}  // namespace ominus::verify
