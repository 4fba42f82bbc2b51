// The gate's third step, for people: gate.md (the verdict, what was compared
// with what, and the findings in one table per kind) and the gate's lines at
// the top of report.md.
#pragma once

#include <string>

#include "gate/gate_inputs.hpp"
#include "gate/gate_options.hpp"
#include "gate/judge.hpp"
#include "report/report.hpp"

namespace ominus::verify {

std::string gate_markdown(const ReportRun& run, const AccuracyTable& accuracy, const GateInputs& inputs,
                          const GateOptions& options, const Judgement& judgement);

// report.md's verdict section: the gate's verdict and how many findings it could not judge.
std::string gate_summary(const Judgement& judgement);

}  // namespace ominus::verify
