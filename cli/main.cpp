// The `ominus` command-line tool.
#include "ominus/tool.hpp"
#ifdef OMINUS_WITH_PEERS
#include "peers_report.hpp"
#endif

int main(int argc, char** argv) {
#ifdef OMINUS_WITH_PEERS
  return ominus::cli::run(argc, argv, ominus::cli::add_peers_command);  // `ominus peers`, when peers are built
#else
  return ominus::cli::run(argc, argv);
#endif
}
