// --sequence NAME, as eval, report, gate and check take it: scipy's names
// ('xyz' extrinsic, 'ZYX' intrinsic) or transforms3d's ('sxyz', 'rzyx').
#pragma once

#include <string>
#include <vector>

#include "ominus/sequence.hpp"

namespace CLI {
class App;
}

namespace ominus::cli {

// For CLI::Option::check: empty for a sequence name, else why not.
std::string sequence_name_error(const std::string& name);

// --sequence A,B of report and gate: judge only in these (repeatable).
void add_sequences_option(CLI::App& command, std::vector<std::string>& names);

// The sequences of names that passed sequence_name_error.
std::vector<Sequence> sequences_named(const std::vector<std::string>& names);

}  // namespace ominus::cli
