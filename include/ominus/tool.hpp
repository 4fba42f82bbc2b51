// The command line of the `ominus` tool, as a library (target ominus::cli): `ominus` is this with
// the in-tree peers' command added, and a consumer's tool (ominus_add_tool)
// is this with the consumer's implementations registered first.
#pragma once

#include <functional>
#include <span>

#include "ominus/implementation.hpp"

namespace CLI {
class App;
}

namespace ominus::cli {

// What a tool adds to the command line: subcommands of its own, and
// implementations that `sweep --impl` accepts by name besides the
// registered ones (`ominus` gives the peers, so that the explorer walks them
// toward lock beside ours; they never join the registry, the gate or report).
struct Extensions {
  std::function<void(CLI::App&)> add_commands;
  std::span<const Implementation* const> sweepable;
};

// Parses argv and runs the subcommand; returns the process's exit status.
int run(int argc, char** argv, const Extensions& extensions = {});

}  // namespace ominus::cli
