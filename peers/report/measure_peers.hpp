// The measuring of `ominus peers`: every property of the catalogue on every
// peer, then against the oracle the errors of the peers (and of analytic, for
// scale) on generic and mixed poses, their sweeps to lock and the ranges of
// their angles, and the same for the peers' (+).
#pragma once

#include <cstddef>
#include <cstdint>
#include <ostream>

#include "peers_results.hpp"

namespace ominus::peer {

// `samples` poses (and pairs) in each sample, drawn with `seed`, which the
// properties run with too; a line on `progress` as each part starts.
PeersResults measure_peers(std::uint64_t seed, std::size_t samples, std::ostream& progress);

}  // namespace ominus::peer
