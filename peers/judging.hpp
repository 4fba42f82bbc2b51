// How the peers are judged: every property of the catalogue that says
// something about them, on the subject of each peer (its inverse and claim,
// the library's compose).  Shared by peers_test.cpp and `ominus peers`.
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
    for (const Implementation* peer : peers()) s.push_back(props::subject_of(*peer));
    return s;
  }();
  return subjects;
}

// Why the property says nothing about the subject, or nullopt when it does.
inline std::optional<std::string_view> not_applicable(const props::Property& property, const props::Subject& subject) {
  if (property.judges == props::Judges::compose) return "judges the library's compose, which every subject shares";
  if (property.judges == props::Judges::jacobian && !subject.has_jacobian) return "value only: no Jacobian to judge";
  return std::nullopt;
}

}  // namespace ominus::peer
