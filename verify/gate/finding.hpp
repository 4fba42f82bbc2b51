// One line of the gate's verdict, and of the peers' watch.
#pragma once

#include <string>

namespace ominus::verify {

struct Finding {
  // regression: fails the gate.  improvement: better than the baseline (update
  // it to keep the gain).  unbaselined: nothing to compare with yet.
  // not_judged: measured and shown, but this run cannot be compared with the
  // baseline (another CPU, other code paths, another sample): neither a
  // regression nor an improvement, whatever the numbers say.
  enum class Kind { regression, improvement, unbaselined, not_judged } kind;
  std::string subject;  // implementation and decade, or benchmark and threads
  std::string what;     // the quantity and both values
  std::string why_not_judged = {};  // not_judged: the reason
};

}  // namespace ominus::verify
