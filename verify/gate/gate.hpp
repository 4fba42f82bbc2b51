// `ominus gate`: the regression gate.  Runs the checks of `ominus report`
// (every property with a fixed and a fresh seed, the mutants, analytic's (-)
// and (+) mutation sets, accuracy against the oracle), compares accuracy per
// implementation and decade of distance to gimbal lock with the committed
// baseline, compares speed -- time ratios of paired benchmarks, each
// implementation against a floor in one run -- with the baseline's, and
// instructions per pose counted under valgrind (deterministic: what wall
// clock on a shared machine cannot give), and writes gate.md beside the other
// reports.  Its steps, one file each: loading (gate_inputs), judging (judge),
// rendering (gate_markdown, gate_junit).  docs/gate.md is the user's account.
#pragma once

#include "gate/gate_options.hpp"

namespace ominus::verify {

// Exit status: 0 when there is no regression and every check passes; 1 on a
// regression or a failed check; 2 when the gate could not run (a bad or
// missing baseline, an unknown implementation, a bad option) or could not
// write one of its files (the message names it).
int gate(const GateOptions& options);

}  // namespace ominus::verify
