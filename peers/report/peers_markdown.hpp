// reports/peers.md: the verdicts, the findings with their counterexamples, and
// the size of the peers' errors, rendered from what measure_peers found.
#pragma once

#include <string>

#include "peers_results.hpp"

namespace ominus::peer {

std::string peers_markdown(const PeersResults& results, const BaselineComparison& baseline);

}  // namespace ominus::peer
