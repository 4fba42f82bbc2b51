// Every property on every peer, each its own test case.  A peer that fails a
// property is a finding (reports/peers.md), not a failure of ours: the case
// prints the shrunk counterexample and records the verdict, and passes.  It
// fails only when the harness itself does (an exception escaping it, a crash).
#include <gtest/gtest.h>

#include <iostream>

#include "check.hpp"
#include "judging.hpp"

namespace ominus::peer {

class PeerJudged : public testing::Test {
 public:
  PeerJudged(const props::Property& property, const props::Subject& peer) : property_(property), peer_(peer) {}

  void TestBody() override {
    const props::CheckOutcome outcome = props::run_property(property_, peer_);
    RecordProperty("verdict", outcome.passed ? "pass" : "fail");
    if (outcome.passed) {
      std::cout << outcome.message << "\n";
      return;
    }
    std::cout << "FINDING: " << peer_.name << " fails " << property_.name << " (" << property_.claim << ") after "
              << outcome.successes << " cases\n"
              << outcome.counterexample << "\n";
  }

 private:
  const props::Property& property_;
  const props::Subject& peer_;
};

}  // namespace ominus::peer

// One test per property that applies and peer, registered by name.
int main(int argc, char** argv) {
  using namespace ominus;
  testing::InitGoogleTest(&argc, argv);
  for (const props::Property& p : props::properties())
    for (const props::Subject& s : peer::peer_subjects()) {
      if (!props::applies(p, s)) continue;
      testing::RegisterTest("Peers", (std::string(p.name) + "__" + s.name).c_str(), nullptr, nullptr, __FILE__,
                            __LINE__, [&p, &s]() -> testing::Test* { return new peer::PeerJudged(p, s); });
    }
  return RUN_ALL_TESTS();
}
