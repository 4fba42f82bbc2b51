// The `ominus` command-line tool.
#include "ominus/tool.hpp"
#ifdef OMINUS_WITH_PEERS
#include "peers.hpp"
#include "subcommands/subcommands.hpp"
#endif

int main(int argc, char** argv) {
#ifdef OMINUS_WITH_PEERS
  // `ominus peers`, and the peers in `ominus sweep --impl`, when peers are built.
  return ominus::cli::run(argc, argv, {ominus::cli::add_peers_subcommand, ominus::peers()});
#else
  return ominus::cli::run(argc, argv);
#endif
}
