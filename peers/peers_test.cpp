// Every property on every peer, each its own test case.  A peer that fails a
// property is a finding (reports/peers.md), not a failure of ours: the case
// prints the shrunk counterexample and records the verdict, and passes.  It
// fails only when the harness itself does (an exception escaping it, a crash).
#include <gtest/gtest.h>

#include <iostream>

#include "check.hpp"
#include "judging.hpp"

namespace ominus::peer {
namespace {

struct Case {
  const props::Property* property;
  const props::Subject* peer;
};

std::vector<Case> all_cases() {
  std::vector<Case> cases;
  for (const props::Property& p : props::properties())
    for (const props::Subject& s : peer_subjects()) cases.push_back({&p, &s});
  return cases;
}

// How GoogleTest lists a case (otherwise as bytes).
void PrintTo(const Case& c, std::ostream* os) { *os << c.property->name << " on " << c.peer->name; }

class PeerJudged : public testing::TestWithParam<Case> {};

TEST_P(PeerJudged, ByProperty) {
  const Case& c = GetParam();
  if (const auto reason = not_applicable(*c.property, *c.peer)) GTEST_SKIP() << *reason;
  const props::CheckOutcome outcome = props::run_property(*c.property, *c.peer);
  RecordProperty("verdict", outcome.passed ? "pass" : "fail");
  if (outcome.passed) {
    std::cout << outcome.message << "\n";
    return;
  }
  std::cout << "FINDING: " << c.peer->name << " fails " << c.property->name << " (" << c.property->claim << ") after "
            << outcome.successes << " cases\n"
            << outcome.counterexample << "\n";
}

INSTANTIATE_TEST_SUITE_P(Peers, PeerJudged, testing::ValuesIn(all_cases()),
                         [](const testing::TestParamInfo<Case>& param_info) {
                           return std::string(param_info.param.property->name) + "__" + param_info.param.peer->name;
                         });

}  // namespace
}  // namespace ominus::peer
