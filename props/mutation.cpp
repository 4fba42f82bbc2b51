#include "mutation.hpp"

#include <cmath>

#include "generators.hpp"
#include "sampling.hpp"

namespace ominus::props {
namespace {

// Bitwise-equal results (NaN equal to NaN) on 2000 poses of the mixed generator.
bool same_results(const Subject& a, const Subject& b, std::uint64_t seed) {
  for (const Pose& t : sample(any_pose(), 2000, seed)) {
    Jacobian Ja, Jb;
    const PoseResult ra = a.inverse(t, &Ja), rb = b.inverse(t, &Jb);
    const auto same = [](double x, double y) { return x == y || (std::isnan(x) && std::isnan(y)); };
    if (ra.status != rb.status || !same(ra.cos_pitch, rb.cos_pitch)) return false;
    for (int i = 0; i < 6; ++i) {
      if (!same(ra.pose[i], rb.pose[i])) return false;
      for (int j = 0; j < 6; ++j)
        if (!same(Ja(i, j), Jb(i, j))) return false;
    }
  }
  return true;
}

}  // namespace

std::vector<MutantVerdict> mutation_analysis(const std::vector<Subject>& mutants, const Subject& original,
                                             std::uint64_t seed, bool every_property, bool shrink) {
  std::vector<MutantVerdict> verdicts;
  for (const Subject& m : mutants) {
    MutantVerdict v;
    v.mutant = &m;
    for (const Property& p : properties()) {
      CheckOutcome outcome = run_property(p, m, {.seed = seed, .failure_is_expected = true, .shrink = shrink});
      if (outcome.passed) continue;
      if (!v.killed) v.outcome = std::move(outcome);
      v.killed = true;
      v.killed_by.emplace_back(p.name);
      if (!every_property) break;
    }
    if (!v.killed) v.equivalent = same_results(m, original, seed);
    verdicts.push_back(std::move(v));
  }
  return verdicts;
}

MutationScore score(const std::vector<MutantVerdict>& verdicts) {
  MutationScore s;
  for (const MutantVerdict& v : verdicts) ++(v.killed ? s.killed : v.equivalent ? s.equivalent : s.survived);
  return s;
}

}  // namespace ominus::props
