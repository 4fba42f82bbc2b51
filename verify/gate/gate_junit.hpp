// The gate's third step, for CI systems: every check as a JUnit test case --
// each property on each implementation with the fixed and the fresh seed,
// each mutant a property must reject, each accuracy cell, each paired
// benchmark, each instruction count, each mutation set.  The failures are the
// gate's regressions; what it could not judge is skipped, with the reason.
// Names do not change from run to run: the seeds are the properties suite's
// <property> entries and are in each failure's text.
#pragma once

#include <vector>

#include "gate/gate_inputs.hpp"
#include "gate/gate_options.hpp"
#include "gate/judge.hpp"
#include "gate/junit.hpp"
#include "report/report.hpp"

namespace ominus::verify {

std::vector<JunitSuite> gate_junit_suites(const ReportRun& run, const AccuracyTable& accuracy,
                                          const GateInputs& inputs, const GateOptions& options,
                                          const Judgement& judgement);

}  // namespace ominus::verify
