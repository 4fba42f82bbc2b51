// The command line of the `ominus` tool, as a library (target ominus::cli): `ominus` is this with
// the in-tree peers' command added, and a consumer's tool (ominus_add_tool)
// is this with the consumer's implementations registered first.
#pragma once

#include <functional>

namespace CLI {
class App;
}

namespace ominus::cli {

// Parses argv and runs the subcommand; returns the process's exit status.
// add_commands, when given, adds subcommands of its own to the parser.
int run(int argc, char** argv, const std::function<void(CLI::App&)>& add_commands = {});

}  // namespace ominus::cli
