#include "report/sequence_accuracy.hpp"

#include <algorithm>
#include <functional>
#include <sstream>

#include "generators.hpp"
#include "report/decade_table.hpp"
#include "report/report_format.hpp"
#include "sampling.hpp"

namespace ominus::verify {
namespace {

// The worst record over the decade across sequences of one family, in
// decade_table's shape: one column per sequence.
template <class Record>
using Columns = std::vector<std::pair<std::string, std::map<int, Record, std::greater<>>>>;

void family_tables(std::ostringstream& md, const std::vector<const SequenceAccuracy*>& family,
                   const std::string& family_name) {
  std::map<int, int, std::greater<>> inverse_cases, compose_cases;
  Columns<Accuracy> inverse;
  Columns<ComposeAccuracy> compose;
  for (const SequenceAccuracy* s : family) {
    for (const auto& [decade, count] : s->inverse_cases) inverse_cases[decade] = std::max(inverse_cases[decade], count);
    for (const auto& [decade, count] : s->compose_cases) compose_cases[decade] = std::max(compose_cases[decade], count);
    inverse.emplace_back(name_of(s->sequence), s->inverse);
    if (!s->compose.empty()) compose.emplace_back(name_of(s->sequence), s->compose);
  }
  const auto finite = [](const auto& a) { return a.cases > a.non_finite; };
  decade_table(
      md, family_name + ", (-)t: rotation in u", "max geodesic angle between the returned and the exact rotation, / u.",
      inverse_cases, inverse, [&](const Accuracy& a) { return finite(a) ? fixed(a.max_rotation_ulps, 1) : "-"; }, 3);
  decade_table(
      md, family_name + ", J(-) by output block", "max relative error of the translation rows and of the angle rows.",
      inverse_cases, inverse, [&](const Accuracy& a) { return finite(a) ? sci(a.max_jacobian_block, 1) : "-"; }, 3);
  if (compose.empty()) return;
  decade_table(
      md, family_name + ", (+): rotation in u", "the same for t1 (+) t2, by decade of its distance to lock.",
      compose_cases, compose,
      [&](const ComposeAccuracy& a) { return finite(a) ? ulps_text(a.max_rotation_ulps) : "-"; }, 3);
  decade_table(
      md, family_name + ", J1(+) and J2(+) by output block", "the larger of J1's and J2's block errors.", compose_cases,
      compose,
      [&](const ComposeAccuracy& a) {
        return finite(a) ? sci(std::max(a.max_J1_block, a.max_J2_block), 1) : std::string("-");
      },
      3);
}

}  // namespace

std::vector<SequenceAccuracy> measure_sequences(const std::vector<props::Subject>& subjects, std::size_t count,
                                                std::uint64_t seed) {
  std::vector<SequenceAccuracy> measured;
  for (const props::Subject& subject : subjects) {
    const Sequence sequence = subject.sequence;
    const std::size_t suffix = subject.name.rfind("_in_" + name_of(sequence));
    OracleSample poses;
    poses.poses = props::sample(props::any_pose(sequence), count, seed);
    for (const Pose& t : poses.poses) poses.truth.push_back(oracle::inverse(t, sequence));
    SequenceAccuracy s{subject.name, subject.name.substr(0, suffix), sequence, measure_by_decade(subject, poses), {}, {}, {}};
    for (const oracle::Inverse& o : poses.truth) ++s.inverse_cases[decade_of(o.cos_pitch)];
    if (subject.provides_compose) {
      ComposeSample pairs;
      pairs.pairs = props::sample(props::compose_pair(sequence), count, seed);
      for (const auto& [t1, t2] : pairs.pairs) pairs.truth.push_back(oracle::compose(t1, t2, sequence));
      s.compose = measure_compose_by_decade({subject}, pairs).front().second;
      for (const oracle::Compose& o : pairs.truth) ++s.compose_cases[decade_of(o.cos_pitch)];
    }
    measured.push_back(std::move(s));
  }
  // In the fixed order of the sequences within each implementation.
  const auto rank = [](Sequence q) {
    return std::find(kAllSequences.begin(), kAllSequences.end(), q) - kAllSequences.begin();
  };
  std::stable_sort(measured.begin(), measured.end(), [&](const SequenceAccuracy& a, const SequenceAccuracy& b) {
    return a.implementation == b.implementation && rank(a.sequence) < rank(b.sequence);
  });
  return measured;
}

std::string sequence_accuracy_markdown(const std::vector<SequenceAccuracy>& measured, std::size_t count,
                                       std::uint64_t seed) {
  std::ostringstream md;
  md << "# Accuracy in other Euler-angle sequences\n\n"
     << "Each implementation judged outside 'xyz' (docs/design.md §12.9), in each of its sequences: " << count
     << " poses and " << count << " pairs per sequence from the properties' generators of that sequence (seed " << seed
     << ": the shapes of its core's lock, mapped exactly), against the oracle in that sequence. Rows: decades of "
        "the distance to that sequence's lock, 1 - |sin a2| (Tait-Bryan) or 1 - |cos a2| (proper Euler); a column "
        "per sequence; the case counts are the largest of the family's columns (the Tait-Bryan sequences share "
        "their poses through D, the proper ones theirs).\n\n";
  std::vector<std::string> names;
  for (const SequenceAccuracy& s : measured)
    if (std::find(names.begin(), names.end(), s.implementation) == names.end()) names.push_back(s.implementation);
  for (const std::string& name : names) {
    md << "## " << name << "\n\n";
    for (const bool proper : {false, true}) {
      std::vector<const SequenceAccuracy*> family;
      for (const SequenceAccuracy& s : measured)
        if (s.implementation == name && s.sequence.proper() == proper) family.push_back(&s);
      family_tables(md, family, proper ? "proper Euler" : "Tait-Bryan");
    }
  }
  return md.str();
}

}  // namespace ominus::verify
