// How the peers are judged: every property of the catalogue that says
// something about them, on the subject of each peer (its inverse and claim,
// its own (+) and claim where it has one, else the recommended (+)).  Shared by peers_test.cpp and `ominus peers`.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "peers.hpp"
#include "properties.hpp"
#include "subject.hpp"

namespace ominus::peer {

inline const std::vector<props::Subject>& peer_subjects() {
  static const std::vector<props::Subject> subjects = [] {
    std::vector<props::Subject> s;
    for (const Implementation* peer : all_peers()) s.push_back(props::subject_of(*peer));
    return s;
  }();
  return subjects;
}

// Which properties a peer gets is the catalogue's one rule.
using props::not_applicable;

}  // namespace ominus::peer
