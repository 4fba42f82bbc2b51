// What the peers' convention tests share: a few generic poses, the peer of a
// name, and J's distance to the oracle's.
#pragma once

#include <gtest/gtest.h>

#include <string_view>
#include <vector>

#include "ominus/oracle.hpp"
#include "peers.hpp"

namespace ominus::peer {

inline constexpr double kU = 0x1p-53;

// Generic poses: no angle near a multiple of pi/2, distinct roll, pitch, yaw
// (so that a swapped order shows).
inline std::vector<Pose> generic_test_poses() {
  std::vector<Pose> poses(4);
  poses[0] << 1.5, -2.25, 0.75, 0.3, -0.7, 1.9;
  poses[1] << -4, 3, 10, -2.6, 1.1, -0.4;
  poses[2] << 0.1, 0.2, -0.3, 1.2, 0.45, -2.9;
  poses[3] << 7, -8, 9, -0.9, -1.25, 2.7;
  return poses;
}

inline const Implementation& peer_named(std::string_view name) {
  for (const Implementation* peer : all_peers())
    if (peer->name == name) return *peer;
  throw std::invalid_argument("no peer " + std::string(name));
}

// |J_peer - J_oracle|_F / |J_oracle|_F at t.
inline double jacobian_distance_to_oracle(const Implementation& peer, const Pose& t) {
  Jacobian J;
  peer.inverse(t, &J);
  const Jacobian exact = oracle::inverse(t).J_inv_t;
  return (J - exact).norm() / exact.norm();
}

}  // namespace ominus::peer
