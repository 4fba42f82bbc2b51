// The property catalogue as GoogleTest tests: one test per property and
// implementation, registered at run time under a stable, readable name (no
// parameter dump, which would hold pointers and change from build to build).
#include <gtest/gtest.h>

#include <rapidcheck.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <optional>

#include "check.hpp"
#include "ominus/verify.hpp"
#include "properties.hpp"

namespace ominus::verify {
namespace {

class PropertyTest : public testing::Test {
 public:
  PropertyTest(const props::Property& property, props::Subject subject, std::optional<int> max_success)
      : property_(property), subject_(std::move(subject)), max_success_(max_success) {}

  void TestBody() override {
    props::CheckOptions options;
    options.max_success = max_success_;
    const props::CheckOutcome outcome = props::run_property(property_, subject_, options);
    if (!outcome.passed)
      FAIL() << property_.claim << "\n"
             << outcome.message << "\nTo replay: RC_PARAMS=\"reproduce=...\" as printed above, with --gtest_filter='*."
             << property_.name << "__" << subject_.name << "'";
    std::cout << outcome.message << "\n";  // with the coverage by decade of distance to lock
  }

 private:
  const props::Property& property_;
  props::Subject subject_;
  std::optional<int> max_success_;
};

// An implementation that declares every sequence is judged in its own with
// RC_PARAMS's case count, and in each of the other 23 with a quarter of it
// (at least 10), which keeps a run's time near that of two sequences;
// OMINUS_EVERY_SEQUENCE_IN_FULL=1 (scripts/long-run) gives them the full count.
constexpr int kOtherSequenceDivisor = 4;

std::optional<int> cases_in(const Implementation& implementation, Sequence sequence) {
  if (sequence == implementation.sequence) return std::nullopt;
  const char* full = std::getenv("OMINUS_EVERY_SEQUENCE_IN_FULL");
  if (full != nullptr && std::string_view(full) == "1") return std::nullopt;
  return std::max(10, rc::detail::configuration().testParams.maxSuccess / kOtherSequenceDivisor);
}

}  // namespace

std::vector<std::string> register_property_tests(std::span<const Implementation* const> implementations,
                                                 std::string_view suite) {
  std::vector<std::string> names;
  const std::string suite_name(suite);
  for (const props::Property& property : props::properties())
    for (const Implementation* implementation : implementations)
      for (const Sequence& sequence : sequences_of(*implementation)) {
        props::Subject subject = props::subject_of(*implementation, sequence);
        if (!props::applies(property, subject)) continue;
        const std::string name = std::string(property.name) + "__" + subject.name;
        const std::optional<int> cases = cases_in(*implementation, sequence);
        testing::RegisterTest(
            suite_name.c_str(), name.c_str(), nullptr, nullptr, __FILE__, __LINE__,
            [&property, subject, cases]() -> testing::Test* { return new PropertyTest(property, subject, cases); });
        names.push_back(suite_name + "." + name);
      }
  return names;
}

std::vector<std::string> register_property_tests(std::initializer_list<const Implementation*> implementations,
                                                 std::string_view suite) {
  return register_property_tests(
      std::span<const Implementation* const>(implementations.begin(), implementations.size()), suite);
}

}  // namespace ominus::verify
