// The mutation scores of the analytic implementation are 100 %: every mutant
// of (-) and of (+) is killed by some property, except sign flips of entries
// that are identically zero, which cannot change any result and are shown to
// be equivalent: for (-) the lower-left block of J(-) and N(1,1) = d x' / d psi,
// for (+) the blocks and entries compose_form.hpp writes as 0.
#include <gtest/gtest.h>

#include "mutation.hpp"
#include "properties.hpp"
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

// J1(+) = [I, -[R1 p2]x E_s(a1); 0, d a3 / d a1] with d a3 / d a1's last
// column (0, 0, 1) and E_s's (0, 0, 1) (so d z3 / d yaw1 = 0); J2(+) =
// [R1, 0; 0, d a3 / d a2] with d a3 / d a2's first column (1, 0, 0).
bool structurally_zero_in_compose(int which, int row, int column) {
  if (row >= 3 && column < 3) return true;
  // d z3 / d yaw1: a turn about z does not move z.
  if (which == 1)
    return (row < 3 && column < 3 && row != column) || (column == 5 && (row == 2 || row == 3 || row == 4));
  return (row < 3 && column >= 3) || (column == 3 && (row == 4 || row == 5));
}

bool structurally_zero_compose(const std::string& name) {
  for (int which = 1; which <= 2; ++which)
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        if (structurally_zero_in_compose(which, i, j) &&
            name == "analytic_compose_sign_J" + std::to_string(which) + "_" + std::to_string(i + 1) +
                        std::to_string(j + 1))
          return true;
  return false;
}

TEST(MutationScore, EveryAnalyticComposeMutantIsKilledOrEquivalent) {
  const Subject* analytic = nullptr;
  for (const Subject& s : registered_subjects())
    if (s.name == "analytic") analytic = &s;
  ASSERT_NE(analytic, nullptr);
  int killed = 0, equivalent = 0;
  for (const MutantVerdict& v : mutation_analysis(analytic_compose_mutants(), *analytic, compose_mutation_options(1))) {
    if (structurally_zero_compose(v.mutant->name)) {
      EXPECT_FALSE(v.killed) << v.mutant->name << " flips a zero: nothing can kill it";
      EXPECT_TRUE(v.equivalent) << v.mutant->name;
      equivalent += v.equivalent ? 1 : 0;
    } else {
      EXPECT_TRUE(v.killed) << v.mutant->name << " survived every property of (+)";
      killed += v.killed ? 1 : 0;
      if (v.killed) std::cout << v.mutant->name << ": killed by " << v.killed_by.front() << "\n";
    }
  }
  EXPECT_EQ(equivalent, 38);  // 18 zeros in J1(+), 20 in J2(+)
  std::cout << killed << " of " << analytic_compose_mutants().size() - 38 << " non-equivalent (+) mutants killed, "
            << equivalent << " equivalent\n";
}

}  // namespace
}  // namespace ominus::props
