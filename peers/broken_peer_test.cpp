// The peers' judging catches a broken adapter: a copy of a correct peer
// (tf2_transform, which passes these properties on generic and near-lock
// poses inside its claim) with one deliberate mistake, on the same seed.  A
// yaw off by 1e-6 rad must fail the properties that compare rotations; a
// translation that is negated but not rotated (R^T forgotten) must fail
// those that compare translations with the oracle or through compose.  The correct peer must pass the same
// properties, so that the failure is the mistake's.
#include <gtest/gtest.h>

#include <string_view>

#include "check.hpp"
#include "conventions_test_support.hpp"
#include "judging.hpp"

namespace ominus::peer {
namespace {

constexpr std::string_view kCorrectPeer = "tf2_transform";
constexpr double kYawOffset = 1e-6;

bool has_peer(std::string_view name) {
  for (const Implementation* p : peers())
    if (p->name == name) return true;
  return false;
}

PoseResult yaw_offset(const Pose& t, Jacobian* J) {
  PoseResult r = peer_named(kCorrectPeer).inverse(t, J);
  r.pose[kYaw] += kYawOffset;
  return r;
}

PoseResult translation_not_rotated(const Pose& t, Jacobian* J) {
  PoseResult r = peer_named(kCorrectPeer).inverse(t, J);
  r.pose.head<3>() = -t.head<3>();
  return r;
}

const props::Property& property_named(std::string_view name) {
  for (const props::Property& p : props::properties())
    if (p.name == name) return p;
  throw std::invalid_argument("no property " + std::string(name));
}

bool passes(std::string_view property, const props::Subject& subject) {
  return props::run_property(property_named(property), subject,
                             {.seed = 1, .failure_is_expected = true, .shrink = false})
      .passed;
}

props::Subject broken(std::string_view name, InverseFunction inverse) {
  const Implementation& correct = peer_named(kCorrectPeer);
  return props::subject_of(Implementation{.name = name,
                                          .summary = correct.summary,
                                          .inverse = inverse,
                                          .accuracy = correct.accuracy,
                                          .has_jacobian = correct.has_jacobian});
}

// The correct peer passes the property on seed 1, the broken copy fails it.
void correct_passes_broken_fails(std::string_view property, std::string_view broken_name, InverseFunction inverse) {
  if (!has_peer(kCorrectPeer)) GTEST_SKIP() << kCorrectPeer << " was not built";
  const props::Subject correct = props::subject_of(peer_named(kCorrectPeer));
  ASSERT_TRUE(passes(property, correct));
  EXPECT_FALSE(passes(property, broken(broken_name, inverse)));
}

// Each case a test of its own, by name (parameterised tests put the
// parameter into the name).
#define OMINUS_BROKEN_PEER_TEST(property, broken_name, inverse) \
  TEST(BrokenPeer, property##__##broken_name) { correct_passes_broken_fails(#property, #broken_name, inverse); }

OMINUS_BROKEN_PEER_TEST(inverse_matches_oracle, tf2_yaw_offset, yaw_offset)
OMINUS_BROKEN_PEER_TEST(compose_with_inverse_is_identity, tf2_yaw_offset, yaw_offset)
OMINUS_BROKEN_PEER_TEST(inverse_is_an_involution, tf2_yaw_offset, yaw_offset)
OMINUS_BROKEN_PEER_TEST(implementations_agree, tf2_yaw_offset, yaw_offset)
// Not inverse_is_an_involution (p -> -p is an involution itself) nor
// implementations_agree (it compares rotations and Jacobians only).
OMINUS_BROKEN_PEER_TEST(inverse_matches_oracle, tf2_translation_not_rotated, translation_not_rotated)
OMINUS_BROKEN_PEER_TEST(compose_with_inverse_is_identity, tf2_translation_not_rotated, translation_not_rotated)

}  // namespace
}  // namespace ominus::peer
