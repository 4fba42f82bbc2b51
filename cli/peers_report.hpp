// `ominus peers`: judges every peer (peers/) by the property catalogue and
// measures its errors against the oracle by decade of distance to gimbal
// lock; writes reports/peers.md.  Built only when a peer is (cli/CMakeLists.txt).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <filesystem>
#include <optional>

namespace ominus::cli {

struct PeersReportOptions {
  std::filesystem::path directory = "reports";
  std::uint64_t seed = 1;  // fixed: the same seed writes the same file
  std::size_t accuracy_samples = 20000;
  // The watch on the peers' behaviour: their verdicts and error sizes
  // compared with DIR/peers.csv (information in peers.md, never a failure),
  // or recorded there with update_baseline.
  std::optional<std::filesystem::path> baseline;
  bool update_baseline = false;
};

// 0 once peers.md is written, whatever the peers' verdicts (they are findings)
// and whatever changed since the baseline; 2 when it cannot read or write.
int peers_report(const PeersReportOptions& options);

// Adds the `peers` subcommand to the tool; it runs from its callback and ends
// the program with peers_report's exit status.
void add_peers_command(CLI::App& app);

}  // namespace ominus::cli
