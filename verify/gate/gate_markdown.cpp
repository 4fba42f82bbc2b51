#include "gate/gate_markdown.hpp"

#include <sstream>

#include "report/report_format.hpp"

namespace ominus::verify {
namespace {

void table(std::ostringstream& md, const std::string& title, const Judgement& judgement, Finding::Kind kind) {
  if (judgement.count(kind) == 0) return;
  const bool not_judged = kind == Finding::Kind::not_judged;
  md << "### " << title << "\n\n| where | what |" << (not_judged ? " why not judged |\n|---|---|---|\n" : "\n|---|---|\n");
  for (const Finding& f : judgement.findings)
    if (f.kind == kind)
      md << "| " << f.subject << " | " << f.what << " |" << (not_judged ? " " + f.why_not_judged + " |" : "") << "\n";
  md << "\n";
}

// gate.md's line on the analytic mutation sets.
std::string mutation_summary(const ReportRun& run) {
  if (run.mutation_sets.empty()) return "- Mutation: not run (--no-mutation).\n";
  std::string line = "- Mutation: ";
  for (const MutationSetRun& set : run.mutation_sets) line += score_line(set) + "; ";
  return line + "a regression is a surviving mutant (mutation.md).\n";
}

}  // namespace

std::string gate_markdown(const ReportRun& run, const AccuracyTable& accuracy, const GateInputs& inputs,
                          const GateOptions& options, const Judgement& judgement) {
  const int regressions = judgement.regressions();
  const bool pass = regressions == 0;
  std::ostringstream md;
  md << "# Regression gate\n\n"
     << "Generated " << now_utc() << " by `ominus gate` on " << machine_description() << ".\n\n"
     << "**Verdict: " << (pass ? "PASS" : "FAIL") << "** - " << regressions << " regression(s).\n\n"
     << "- Properties: " << props::properties().size() << " on each of " << run.subjects.size()
     << " implementations, seeds " << run.fixed_seed << " (fixed) and " << run.fresh_seed
     << " (fresh); reference mutants rejected: " << run.mutants_rejected() << " of " << run.mutant_runs.size()
     << ".\n"
     << mutation_summary(run) << "- Accuracy: " << accuracy.size()
     << " (implementation, decade of 1 - |a_x|) cells from " << options.report.accuracy_samples
     << " mixed poses and as many pairs for (+) (cells \"NAME (+)\"), seed " << run.fixed_seed << ", against "
     << (options.update_baseline ? std::string("nothing (this run is the new baseline)")
                                 : (options.baseline / "accuracy.csv").string() + " (" +
                                       std::to_string(inputs.accuracy_baseline.samples) + " poses)")
     << "; a regression is an error above twice its baseline, or more non-finite or singular results.\n";
  if (options.bench_json)
    md << "- Speed: " << inputs.speed.size() << " benchmarks of " << options.bench_json->string()
       << " (paired/*: each implementation's batches alternating with the floor's, scalar or vector), each the "
          "median over repetitions of its time / its partner's; a regression is a ratio more than "
       << fixed(100 * options.speed_tolerance, 0) << " % above " << (options.baseline / "speed.csv").string()
       << (options.update_baseline
               ? ""
               : " (each ratio the highest of " + std::to_string(inputs.speed_baseline.runs) + " run(s))")
       << (judgement.speed_not_judged.empty() ? "" : "; **not judged here**: " + judgement.speed_not_judged)
       << ".\n";
  else
    md << "- Speed: not checked (no benchmark results given).\n";
  if (options.instructions_csv)
    md << "- Instructions: " << inputs.instructions.counts.size() << " counts per pose of "
       << options.instructions_csv->string() << " ((-)t with J, (+) with J1 and J2, per implementation; "
       << inputs.instructions.tool << ", SIMD level " << inputs.instructions.simd_level << ", "
       << inputs.instructions.libm << "), deterministic; a regression is a count more than "
       << fixed(100 * options.instruction_tolerance, 1) << " % above "
       << (options.baseline / "instructions.csv").string()
       << (judgement.instructions_not_judged.empty() ? ""
                                                     : "; **not judged here**: " + judgement.instructions_not_judged)
       << ".\n";
  for (const std::string& spec : options.inject) md << "- Injected on purpose: `" << spec << "`.\n";
  md << "\n";
  table(md, "Regressions", judgement, Finding::Kind::regression);
  table(md, "Improvements (update the baseline to keep them)", judgement, Finding::Kind::improvement);
  table(md, "Not judged (shown only: neither a regression nor an improvement)", judgement,
        Finding::Kind::not_judged);
  if (const int n = judgement.count(Finding::Kind::unbaselined); n > 0)
    md << n << " measurement(s) have no baseline yet (new implementations, decades or benchmarks): "
       << "`ominus gate --update-baseline` records them.\n";
  return md.str();
}

std::string gate_summary(const Judgement& judgement) {
  const int regressions = judgement.regressions(), not_judged = judgement.count(Finding::Kind::not_judged);
  std::ostringstream summary;
  summary << "**Regression gate: " << (regressions == 0 ? "PASS" : "FAIL") << "** - " << regressions
          << " regression(s) against the baseline";
  if (not_judged > 0) summary << ", " << not_judged << " finding(s) not judged on this machine";
  summary << "; details in [gate.md](gate.md).\n\n";
  return summary.str();
}

}  // namespace ominus::verify
