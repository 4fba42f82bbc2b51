// Each property fails on the mutants it lists: a property that cannot fail
// proves nothing.  And every mutant is rejected by some property.
#include <gtest/gtest.h>

#include "check.hpp"

namespace ominus::props {
namespace {

// One test per property and mutant it must reject, registered by name
// (a parameterised test would put a dump of pointers into the test's name).
class PropertyRejects : public testing::Test {
 public:
  PropertyRejects(const Property& property, const Subject* mutant) : property_(property), mutant_(mutant) {}
  void TestBody() override {
    ASSERT_NE(mutant_, nullptr) << "a property lists a mutant that does not exist";
    const CheckOutcome outcome =
        run_property(property_, *mutant_, {.seed = std::nullopt, .failure_is_expected = true, .shrink = false});
    EXPECT_FALSE(outcome.passed) << property_.name << " did not reject " << mutant_->name << ":\n" << outcome.message;
    if (!outcome.passed)
      std::cout << "rejected after " << outcome.successes << " passing cases, at\n" << outcome.counterexample << "\n";
  }

 private:
  const Property& property_;
  const Subject* mutant_;
};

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

int main(int argc, char** argv) {
  using namespace ominus::props;
  testing::InitGoogleTest(&argc, argv);
  for (const Property& p : properties())
    for (std::string_view name : p.must_reject) {
      const Subject* mutant = find_mutant(name);
      testing::RegisterTest("Rejects", (std::string(p.name) + "__" + std::string(name)).c_str(), nullptr, nullptr,
                            __FILE__, __LINE__, [&p, mutant]() -> testing::Test* { return new PropertyRejects(p, mutant); });
    }
  return RUN_ALL_TESTS();
}
