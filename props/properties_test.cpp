// Every property of the catalogue, on every registered implementation.
#include <gtest/gtest.h>

#include "check.hpp"

namespace ominus::props {
namespace {

struct Case {
  const Property* property;
  Subject subject;
};

std::vector<Case> all_cases() {
  std::vector<Case> cases;
  for (const Property& p : properties())
    for (const Subject& s : registered_subjects()) cases.push_back({&p, s});
  return cases;
}

class PropertyHolds : public testing::TestWithParam<Case> {};

TEST_P(PropertyHolds, OnImplementation) {
  const Case& c = GetParam();
  const CheckOutcome outcome = run_property(*c.property, c.subject);
  if (!outcome.passed)
    FAIL() << c.property->claim << "\n"
           << outcome.message << "\nTo replay: RC_PARAMS=\"reproduce=...\" as printed "
           << "above, with --gtest_filter='*" << c.property->name << "*" << c.subject.name << "*'";
  else
    std::cout << outcome.message << "\n";  // with the coverage by decade of distance to lock
}

INSTANTIATE_TEST_SUITE_P(Catalogue, PropertyHolds, testing::ValuesIn(all_cases()),
                         [](const testing::TestParamInfo<Case>& param_info) {
                           return std::string(param_info.param.property->name) + "__" +
                                  std::string(param_info.param.subject.name);
                         });

}  // namespace
}  // namespace ominus::props
