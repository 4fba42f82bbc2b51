// `ominus peers`: judges every peer by the property catalogue, measures its
// errors against the oracle by decade of distance to gimbal lock, and writes
// DIR/peers.md.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>

namespace ominus::peer {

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
// Progress and errors go to stderr.
int peers_report(const PeersReportOptions& options);

}  // namespace ominus::peer
