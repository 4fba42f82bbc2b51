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

// The peers that were built, in the order of the generated peers.list.
std::span<const Implementation* const> peers();

// "MRPT 2.5.8, Ceres 2.1.0, ...": the libraries the peers were built against.
std::string_view peer_libraries();

}  // namespace ominus
