// A property failing the way a real failure does (no expected-failure
// listener), on the mutant yaw_offset: replay_test.sh checks that the output
// carries the seed and a reproduce string, and that the reproduce string
// replays the same counterexample.  Not a test by itself: it fails on purpose.
#include <gtest/gtest.h>

#include "check.hpp"

namespace ominus::props {
namespace {

TEST(ReplayDemo, PropertyFailsOnAMutant) {
  const Property* property = nullptr;
  for (const Property& p : properties())
    if (p.name == "inverse_matches_oracle") property = &p;
  ASSERT_NE(property, nullptr);
  const CheckOutcome outcome = run_property(*property, *find_mutant("yaw_offset"));
  EXPECT_TRUE(outcome.passed) << outcome.message;
}

}  // namespace
}  // namespace ominus::props
