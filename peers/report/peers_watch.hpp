// The watch on the peers' behaviour: their verdicts and error sizes, against
// those of a baseline run (a library upgrade that fixed or broke something),
// as information, never a failure.
#pragma once

#include <filesystem>
#include <optional>

#include "gate/baseline.hpp"
#include "peers_results.hpp"

namespace ominus::peer {

// Each applicable verdict, and the largest errors on generic poses (and pairs).
verify::WatchTable watch_table(const PeersResults& results);

// Compared with DIR/peers.csv, or recorded there with `update`; not compared
// without a directory.  Throws when the file cannot be read or written.
BaselineComparison compare_with_baseline(const verify::WatchTable& watch,
                                         const std::optional<std::filesystem::path>& baseline, bool update);

}  // namespace ominus::peer
