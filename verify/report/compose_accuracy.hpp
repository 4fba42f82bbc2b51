// Accuracy of each implementation's (+) against the oracle, per decade of the
// distance of t1 (+) t2 to its gimbal lock: rotation, translation, J1 and J2
// by output block, and each against the implementation's claim for (+).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "ominus/oracle.hpp"
#include "subject.hpp"

namespace ominus::verify {

struct ComposeSample {
  std::vector<std::pair<Pose, Pose>> pairs;
  std::vector<oracle::Compose> truth;
};

// `count` draws of the properties' pair generator (compose_pair), with the oracle's results.
ComposeSample compose_oracle_sample(std::size_t count, std::uint64_t seed);

struct ComposeAccuracy {
  int cases = 0;
  double max_rotation_ulps = 0;     // geodesic angle / u
  double max_translation_ulps = 0;  // |dp3| / (u (|p1| + |p2|))
  double max_J1_block = 0, max_J2_block = 0;  // by output block, relative (props/error_model.hpp)
  double max_rotation_claim_ratio = 0;        // error / claimed tolerance, inside the claimed domain
  double max_jacobian_claim_ratio = 0;        // the larger of J1's and J2's
  int non_finite = 0;                         // a non-finite pose, J1 or J2 entry
  int singular = 0;                           // of which flagged singular
};
using ComposeAccuracyByDecade = std::map<int, ComposeAccuracy, std::greater<>>;
using ComposeAccuracyBySubject = std::vector<std::pair<std::string, ComposeAccuracyByDecade>>;

// Those subjects that provide their own (+), in order.
ComposeAccuracyBySubject measure_compose_by_decade(const std::vector<props::Subject>& subjects,
                                                   const ComposeSample& sample);

// The (+) part of reports/accuracy.md.
std::string compose_accuracy_markdown(const ComposeAccuracyBySubject& measured, const ComposeSample& sample,
                                      std::uint64_t seed);

}  // namespace ominus::verify
