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

class BrokenPeer : public testing::TestWithParam<std::string_view> {
 protected:
  void SetUp() override {
    if (!has_peer(kCorrectPeer)) GTEST_SKIP() << kCorrectPeer << " was not built";
  }
};

TEST_P(BrokenPeer, YawOffsetFailsWhatTheCorrectPeerPasses) {
  const props::Subject correct = props::subject_of(peer_named(kCorrectPeer));
  ASSERT_TRUE(passes(GetParam(), correct));
  EXPECT_FALSE(passes(GetParam(), broken("tf2_yaw_offset", yaw_offset)));
}

INSTANTIATE_TEST_SUITE_P(RotationProperties, BrokenPeer,
                         testing::Values("inverse_matches_oracle", "compose_with_inverse_is_identity",
                                         "inverse_is_an_involution", "implementations_agree"));

class BrokenTranslation : public BrokenPeer {};

TEST_P(BrokenTranslation, UnrotatedTranslationFailsWhatTheCorrectPeerPasses) {
  const props::Subject correct = props::subject_of(peer_named(kCorrectPeer));
  ASSERT_TRUE(passes(GetParam(), correct));
  EXPECT_FALSE(passes(GetParam(), broken("tf2_translation_not_rotated", translation_not_rotated)));
}

// Not inverse_is_an_involution (p -> -p is an involution itself) nor implementations_agree (it compares
// rotations and Jacobians only).
INSTANTIATE_TEST_SUITE_P(TranslationProperties, BrokenTranslation,
                         testing::Values("inverse_matches_oracle", "compose_with_inverse_is_identity"));

}  // namespace
}  // namespace ominus::peer
