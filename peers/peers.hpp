// The peers: implementations of (-)t (and of (+), where the library has one) from other libraries (MRPT, Ceres,
// Orocos KDL, tf2, Bullet, urdfdom_headers, Eigen), each behind the one interface (include/ominus/implementation.hpp)
// and built when its Debian package is found (peers/CMakeLists.txt).  They go
// through the same properties as ours; their failures are findings
// (reports/peers.md), not test failures.
#pragma once

#include <span>
#include <string_view>

#include "ominus/implementation.hpp"

namespace ominus {

// Every peer that was built, each in its own sequence (Implementation::sequence), in the order of the generated
// peers.list: what `ominus peers` judges.
std::span<const Implementation* const> all_peers();

// Those of them in extrinsic 'xyz': what the tools that judge in 'xyz' only take (`ominus sweep --impl peers`, the
// benchmarks), so that a peer in another sequence is never compared with the 'xyz' oracle.
std::span<const Implementation* const> peers();

// "MRPT 2.5.8, Ceres 2.1.0, ...": the libraries the peers were built against.
std::string_view peer_libraries();

}  // namespace ominus
