// The subcommands of the tool, each added to the command line the same way:
// its options, and a callback that runs it once the command line is parsed and
// ends the parse with its exit status (a CLI::RuntimeError, which CLI11_PARSE
// returns).
#pragma once

namespace CLI {
class App;
}

namespace ominus::cli {

// `ominus peers` (subcommands/peers.cpp): built into the `ominus` tool only, with the peers.
void add_peers_subcommand(CLI::App& app);

}  // namespace ominus::cli
