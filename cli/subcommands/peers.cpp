// `ominus peers`: its options; the work is the peers' report's (peers/report/).
#include <CLI/CLI.hpp>
#include <memory>

#include "peers_report.hpp"
#include "subcommands/subcommands.hpp"

namespace ominus::cli {

void add_peers_subcommand(CLI::App& app) {
  auto options = std::make_shared<peer::PeersReportOptions>();
  auto* command = app.add_subcommand(
      "peers",
      "Judge every peer (implementations from other libraries, peers/) by the property catalogue, measure its\n"
      "  errors against the oracle by decade of distance to lock, and write peers.md.  Peer failures are\n"
      "  findings: the exit status is 0 once the report is written.");
  command->add_option("--out", options->directory, "Directory for the report")->capture_default_str();
  command->add_option("--seed", options->seed, "The seed of the properties and of the sample")->capture_default_str();
  command->add_option("--samples", options->accuracy_samples, "Poses in the accuracy sample")->capture_default_str();
  command->add_option("--baseline", options->baseline,
                      "Directory of peers.csv: report what changed in the peers' verdicts and error sizes "
                      "(information)");
  command->add_flag("--update-baseline", options->update_baseline, "Record this run in the baseline's peers.csv");
  command->callback([options] { throw CLI::RuntimeError(peer::peers_report(*options)); });
}

}  // namespace ominus::cli
