// What `ominus peers` finds, as plain data: the verdicts of the property
// catalogue on every peer, how close to lock each one's rotation stays right,
// the ranges of its angles, and the size of its errors against the oracle
// (measure_peers.hpp measures it, peers_markdown.hpp renders it).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "angle_ranges.hpp"
#include "check.hpp"
#include "gate/baseline.hpp"
#include "near_lock_sweep.hpp"
#include "ominus/implementation.hpp"
#include "properties.hpp"
#include "report/accuracy.hpp"
#include "report/compose_accuracy.hpp"
#include "subject.hpp"

namespace ominus::peer {

// One property on one peer: its outcome, or why the property says nothing about the peer.
struct Verdict {
  const props::Property* property;
  const props::Subject* peer;
  std::optional<std::string_view> not_applicable;
  props::CheckOutcome outcome;
};

// One subject next to lock and in its angles.
struct LockVerdict {
  const props::Subject* subject;
  NearLockSweep sweep;
  AngleRanges mixed_ranges;    // over the mixed poses
  AngleRanges generic_ranges;  // over the generic poses: what reading the angles as canonical costs
};

// (+), for the subjects that provide one; every vector in the order of `composing`.
struct ComposeResults {
  std::vector<const props::Subject*> composing;  // analytic, for scale, and the peers with a (+)
  std::vector<NearLockSweep> lock_sweeps;            // to the lock of t1 (+) t2
  std::size_t generic_pairs = 0;
  double closest_generic_pair = 1;  // the smallest 1 - |a_x| of t1 (+) t2 over the generic pairs
  std::vector<verify::ComposeAccuracy> generic_accuracy;
  std::size_t sampled_pairs = 0;  // of the properties' pair generator
  std::vector<verify::ComposeAccuracyByDecade> by_decade, reduced_by_decade;
};

struct PeersResults {
  std::uint64_t seed = 0;
  std::string machine;
  std::string_view libraries;                   // what the peers were built against
  std::vector<const Implementation*> peers;     // as built
  std::vector<const props::Subject*> judged;    // the peers' subjects, the verdicts' columns
  std::vector<Verdict> verdicts;                // by property, then in the order of `judged`
  std::vector<const props::Subject*> measured;  // analytic, for scale, then the peers
  // In the order of `measured`:
  std::size_t generic_poses = 0, mixed_poses = 0;
  std::vector<verify::Accuracy> generic_accuracy;
  std::vector<verify::AccuracyByDecade> by_decade, reduced_by_decade;  // on the mixed poses
  std::vector<LockVerdict> lock_verdicts;
  std::optional<ComposeResults> compose;  // only when a peer provides a (+)
};

// A failure of a property that applies: a finding about the peer.
inline bool is_finding(const Verdict& v) { return !v.not_applicable && !v.outcome.passed; }

// The watch against the baseline's peers.csv (peers_watch.hpp).
struct BaselineComparison {
  enum class Kind { not_compared, recorded, compared } kind = Kind::not_compared;
  std::filesystem::path file;            // DIR/peers.csv
  std::vector<verify::Finding> changes;  // when compared
};

}  // namespace ominus::peer
