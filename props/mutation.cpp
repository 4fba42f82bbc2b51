#include "mutation.hpp"

#include <cmath>

#include "generators.hpp"
#include "sampling.hpp"

namespace ominus::props {
namespace {

bool same(double x, double y) { return x == y || (std::isnan(x) && std::isnan(y)); }

bool same_result(const PoseResult& a, const PoseResult& b) {
  if (a.status != b.status || !same(a.cos_pitch, b.cos_pitch)) return false;
  for (int i = 0; i < 6; ++i)
    if (!same(a.pose[i], b.pose[i])) return false;
  return true;
}

bool same_jacobian(const Jacobian& A, const Jacobian& B) {
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      if (!same(A(i, j), B(i, j))) return false;
  return true;
}

// Bitwise-equal results (NaN equal to NaN) on 2000 poses of the mixed
// generator, and of (+) on 2000 pairs of its generator.
bool same_results(const Subject& a, const Subject& b, std::uint64_t seed) {
  for (const Pose& t : sample(any_pose(), 2000, seed)) {
    Jacobian Ja, Jb;
    if (!same_result(a.inverse(t, &Ja), b.inverse(t, &Jb)) || !same_jacobian(Ja, Jb)) return false;
  }
  if (!a.provides_compose) return true;
  for (const auto& [t1, t2] : sample(compose_pair(), 2000, seed)) {
    Jacobian J1a, J2a, J1b, J2b;
    if (!same_result(a.compose(t1, t2, &J1a, &J2a), b.compose(t1, t2, &J1b, &J2b)) || !same_jacobian(J1a, J1b) ||
        !same_jacobian(J2a, J2b))
      return false;
  }
  return true;
}

}  // namespace

std::vector<MutantVerdict> mutation_analysis(const std::vector<Subject>& mutants, const Subject& original,
                                             const MutationOptions& options) {
  std::vector<MutantVerdict> verdicts;
  for (const Subject& m : mutants) {
    MutantVerdict v;
    v.mutant = &m;
    for (const Property& p : properties()) {
      if ((options.selects != nullptr && !options.selects(p)) || !applies(p, m)) continue;
      CheckOutcome outcome =
          run_property(p, m,
                       {.seed = options.seed,
                        .failure_is_expected = true,
                        .shrink = options.shrink,
                        .max_success = options.cases});
      if (outcome.passed) continue;
      if (!v.killed) v.outcome = std::move(outcome);
      v.killed = true;
      v.killed_by.emplace_back(p.name);
      if (!options.every_property) break;
    }
    if (!v.killed) v.equivalent = same_results(m, original, options.seed);
    verdicts.push_back(std::move(v));
  }
  return verdicts;
}

MutationOptions compose_mutation_options(std::uint64_t seed) {
  return {.seed = seed, .every_property = false, .shrink = true, .selects = judges_compose, .cases = 25};
}

MutationScore score(const std::vector<MutantVerdict>& verdicts) {
  MutationScore s;
  for (const MutantVerdict& v : verdicts) ++(v.killed ? s.killed : v.equivalent ? s.equivalent : s.survived);
  return s;
}

}  // namespace ominus::props
