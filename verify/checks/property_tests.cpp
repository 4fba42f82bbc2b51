// The property catalogue as GoogleTest tests: one test per property and
// implementation, registered at run time under a stable, readable name (no
// parameter dump, which would hold pointers and change from build to build).
#include <gtest/gtest.h>

#include <iostream>

#include "check.hpp"
#include "ominus/verify.hpp"
#include "properties.hpp"

namespace ominus::verify {
namespace {

class PropertyTest : public testing::Test {
 public:
  PropertyTest(const props::Property& property, props::Subject subject)
      : property_(property), subject_(std::move(subject)) {}

  void TestBody() override {
    const props::CheckOutcome outcome = props::run_property(property_, subject_);
    if (!outcome.passed)
      FAIL() << property_.claim << "\n"
             << outcome.message << "\nTo replay: RC_PARAMS=\"reproduce=...\" as printed above, with --gtest_filter='*."
             << property_.name << "__" << subject_.name << "'";
    std::cout << outcome.message << "\n";  // with the coverage by decade of distance to lock
  }

 private:
  const props::Property& property_;
  props::Subject subject_;
};

}  // namespace

std::vector<std::string> register_property_tests(std::span<const Implementation* const> implementations,
                                                 std::string_view suite) {
  std::vector<std::string> names;
  const std::string suite_name(suite);
  for (const props::Property& property : props::properties())
    for (const Implementation* implementation : implementations) {
      props::Subject subject = props::subject_of(*implementation);
      if (!props::applies(property, subject)) continue;
      const std::string name = std::string(property.name) + "__" + subject.name;
      testing::RegisterTest(suite_name.c_str(), name.c_str(), nullptr, nullptr, __FILE__, __LINE__,
                            [&property, subject]() -> testing::Test* { return new PropertyTest(property, subject); });
      names.push_back(suite_name + "." + name);
    }
  return names;
}

std::vector<std::string> register_property_tests(std::initializer_list<const Implementation*> implementations,
                                                 std::string_view suite) {
  return register_property_tests(std::span<const Implementation* const>(implementations.begin(), implementations.size()),
                                 suite);
}

}  // namespace ominus::verify
