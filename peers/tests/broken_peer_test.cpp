// The peers' judging catches a broken adapter: a copy of a correct peer with
// one deliberate mistake, on the same seed; the correct peer must pass the same
// properties, so that the failure is the mistake's.
// (-)t, on tf2_transform (which passes these properties on generic and
// near-lock poses inside its claim): a yaw off by 1e-6 rad must fail the
// properties that compare rotations; a translation that is negated but not
// rotated (R^T forgotten) must fail those that compare translations with the
// oracle or through compose.
// (+), on kdl_frame (value only) and ceres_jet_value (with J1 and J2): the
// Frame product in the wrong order, a yaw off by 1e-6 rad, and one entry of J1
// or J2 with its sign flipped.
#include <gtest/gtest.h>

#include <string_view>

#include "check.hpp"
#include "conventions_test_support.hpp"
#include "judging.hpp"

namespace ominus::peer {
namespace {

constexpr std::string_view kCorrectPeer = "tf2_transform";
constexpr std::string_view kValueOnlyComposePeer = "kdl_frame";
constexpr std::string_view kComposeJacobianPeer = "ceres_jet_value";
constexpr double kYawOffset = 1e-6;

bool has_peer(std::string_view name) {
  for (const Implementation* p : all_peers())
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

// t2 (+) t1: a product in the wrong order (still associative, and still the
// identity with (-)t on either side: only the oracle sees it).
PoseResult product_reversed(const Pose& t1, const Pose& t2, Jacobian* J1, Jacobian* J2) {
  return peer_named(kValueOnlyComposePeer).compose(t2, t1, J2, J1);
}

PoseResult compose_yaw_offset(const Pose& t1, const Pose& t2, Jacobian* J1, Jacobian* J2) {
  PoseResult r = peer_named(kValueOnlyComposePeer).compose(t1, t2, J1, J2);
  r.pose[kYaw] += kYawOffset;
  return r;
}

PoseResult J1_entry_flipped(const Pose& t1, const Pose& t2, Jacobian* J1, Jacobian* J2) {
  const PoseResult r = peer_named(kComposeJacobianPeer).compose(t1, t2, J1, J2);
  if (J1 != nullptr) (*J1)(kPitch, kRoll) = -(*J1)(kPitch, kRoll);  // d pitch3 / d roll1
  return r;
}

PoseResult J2_entry_flipped(const Pose& t1, const Pose& t2, Jacobian* J1, Jacobian* J2) {
  const PoseResult r = peer_named(kComposeJacobianPeer).compose(t1, t2, J1, J2);
  if (J2 != nullptr) (*J2)(kY, kX) = -(*J2)(kY, kX);  // d y3 / d x2, an entry of R1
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

// A copy of the peer with its (-)t or its (+) replaced.
props::Subject broken(std::string_view peer, std::string_view name, InverseFunction inverse) {
  Implementation copy = peer_named(peer);
  copy.name = name;
  copy.inverse = inverse;
  return props::subject_of(copy);
}
props::Subject broken(std::string_view peer, std::string_view name, ComposeFunction compose) {
  Implementation copy = peer_named(peer);
  copy.name = name;
  copy.compose = compose;
  return props::subject_of(copy);
}

// The correct peer passes the property on seed 1, the broken copy fails it.
template <class Function>
void correct_passes_broken_fails(std::string_view peer, std::string_view property, std::string_view broken_name,
                                 Function mistake) {
  if (!has_peer(peer)) GTEST_SKIP() << peer << " was not built";
  ASSERT_TRUE(passes(property, props::subject_of(peer_named(peer))));
  EXPECT_FALSE(passes(property, broken(peer, broken_name, mistake)));
}

// Each case a test of its own, by name (parameterised tests put the
// parameter into the name).
#define OMINUS_BROKEN_PEER_TEST(peer, property, broken_name, mistake) \
  TEST(BrokenPeer, property##__##broken_name) { correct_passes_broken_fails(peer, #property, #broken_name, mistake); }

OMINUS_BROKEN_PEER_TEST(kCorrectPeer, inverse_matches_oracle, tf2_yaw_offset, yaw_offset)
OMINUS_BROKEN_PEER_TEST(kCorrectPeer, compose_with_inverse_is_identity, tf2_yaw_offset, yaw_offset)
OMINUS_BROKEN_PEER_TEST(kCorrectPeer, inverse_is_an_involution, tf2_yaw_offset, yaw_offset)
OMINUS_BROKEN_PEER_TEST(kCorrectPeer, implementations_agree, tf2_yaw_offset, yaw_offset)
// Not inverse_is_an_involution (p -> -p is an involution itself) nor
// implementations_agree (it compares rotations and Jacobians only).
OMINUS_BROKEN_PEER_TEST(kCorrectPeer, inverse_matches_oracle, tf2_translation_not_rotated, translation_not_rotated)
OMINUS_BROKEN_PEER_TEST(kCorrectPeer, compose_with_inverse_is_identity, tf2_translation_not_rotated,
                        translation_not_rotated)

OMINUS_BROKEN_PEER_TEST(kValueOnlyComposePeer, compose_matches_oracle, kdl_product_reversed, product_reversed)
OMINUS_BROKEN_PEER_TEST(kValueOnlyComposePeer, compose_matches_oracle, kdl_compose_yaw_offset, compose_yaw_offset)
OMINUS_BROKEN_PEER_TEST(kValueOnlyComposePeer, compose_is_associative, kdl_compose_yaw_offset, compose_yaw_offset)
OMINUS_BROKEN_PEER_TEST(kComposeJacobianPeer, compose_matches_oracle, ceres_J1_entry_flipped, J1_entry_flipped)
OMINUS_BROKEN_PEER_TEST(kComposeJacobianPeer, compose_matches_oracle, ceres_J2_entry_flipped, J2_entry_flipped)

}  // namespace
}  // namespace ominus::peer
