// Each property fails on the mutants it lists: a property that cannot fail
// proves nothing.  And every mutant is rejected by some property.
#include <gtest/gtest.h>

#include "check.hpp"

namespace ominus::props {
namespace {

struct Case {
  const Property* property;
  const Subject* mutant;
};

std::vector<Case> all_cases() {
  std::vector<Case> cases;
  for (const Property& p : properties())
    for (std::string_view name : p.must_reject) cases.push_back({&p, find_mutant(name)});
  return cases;
}

class PropertyRejects : public testing::TestWithParam<Case> {};

TEST_P(PropertyRejects, Mutant) {
  const Case& c = GetParam();
  ASSERT_NE(c.mutant, nullptr) << "a property lists a mutant that does not exist";
  const CheckOutcome outcome =
      run_property(*c.property, *c.mutant, {.seed = std::nullopt, .failure_is_expected = true, .shrink = false});
  EXPECT_FALSE(outcome.passed) << c.property->name << " did not reject " << c.mutant->name << ":\n" << outcome.message;
  if (!outcome.passed)
    std::cout << "rejected after " << outcome.successes << " passing cases, at\n" << outcome.counterexample << "\n";
}

INSTANTIATE_TEST_SUITE_P(Catalogue, PropertyRejects, testing::ValuesIn(all_cases()),
                         [](const testing::TestParamInfo<Case>& param_info) {
                           return std::string(param_info.param.property->name) + "__" +
                                  std::string(param_info.param.mutant->name);
                         });

TEST(Mutants, EachIsListedByAtLeastOneProperty) {
  for (const Subject& m : reference_mutants()) {
    bool listed = false;
    for (const Property& p : properties())
      for (std::string_view name : p.must_reject) listed = listed || name == m.name;
    EXPECT_TRUE(listed) << m.name;
  }
}

TEST(Catalogue, EveryPropertyMustRejectSomeMutant) {
  for (const Property& p : properties()) EXPECT_FALSE(p.must_reject.empty()) << p.name;
}

}  // namespace
}  // namespace ominus::props
