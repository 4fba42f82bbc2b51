// The mutation score of the analytic implementation is 100 %: every mutant is
// killed by some property, except sign flips of entries that are identically
// zero (the lower-left block of J(-) and N(1,1) = d x' / d psi), which cannot
// change any result and are shown to be equivalent.
#include <gtest/gtest.h>

#include "mutation.hpp"
#include "ominus/implementation.hpp"

namespace ominus::props {
namespace {

bool structurally_zero(const std::string& name) {
  for (int i = 3; i < 6; ++i)
    for (int j = 0; j < 3; ++j)
      if (name == "analytic_sign_J" + std::to_string(i + 1) + std::to_string(j + 1)) return true;
  return name == "analytic_sign_J14";
}

TEST(MutationScore, EveryAnalyticMutantIsKilledOrEquivalent) {
  const Subject* analytic = nullptr;
  for (const Subject& s : registered_subjects())
    if (s.name == "analytic") analytic = &s;
  ASSERT_NE(analytic, nullptr);
  int killed = 0;
  for (const MutantVerdict& v :
       mutation_analysis(analytic_mutants(), *analytic, 1, /*every_property=*/false, /*shrink=*/false)) {
    if (structurally_zero(v.mutant->name)) {
      EXPECT_FALSE(v.killed) << v.mutant->name << " flips a zero: nothing can kill it";
      EXPECT_TRUE(v.equivalent) << v.mutant->name;
    } else {
      EXPECT_TRUE(v.killed) << v.mutant->name << " survived every property";
      killed += v.killed ? 1 : 0;
      if (v.killed) std::cout << v.mutant->name << ": killed by " << v.killed_by.size() << " properties\n";
    }
  }
  std::cout << killed << " of " << analytic_mutants().size() - 10 << " non-equivalent mutants killed\n";
}

}  // namespace
}  // namespace ominus::props
