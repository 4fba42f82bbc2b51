// `ominus report`: runs the property catalogue and measures accuracy, then
// writes reports/report.md, errata.md, mutation.md and accuracy.md.  Every
// number in them comes from the run that wrote them.  `ominus gate` runs the
// same checks and compares them with a baseline (gate.hpp).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "check.hpp"
#include "gate/bench_results.hpp"
#include "mutation.hpp"
#include "report/accuracy.hpp"
#include "report/compose_accuracy.hpp"
#include "report/errata.hpp"
#include "report/sequence_accuracy.hpp"
#include "subject.hpp"

namespace ominus::verify {

struct ReportOptions {
  std::filesystem::path directory = "reports";
  std::uint64_t fixed_seed = 1;             // the reproducible run
  std::optional<std::uint64_t> fresh_seed;  // the exploratory run; drawn when absent
  std::size_t accuracy_samples = 20000;     // in each other sequence a tenth of it
  std::vector<Sequence> sequences;          // judge only in these; empty: every sequence declared
  bool mutation_analysis = true;            // the analytic mutation sets of (-) and (+) (the longest step)
  std::vector<props::Subject> subjects;     // empty: every registered implementation
  // Implementations in their other sequences (docs/design.md §12.9); with
  // `subjects` empty: every in-tree implementation in its other sequences.
  std::vector<props::Subject> sequence_subjects;
};

struct PropertyRun {
  const props::Property* property;
  std::string subject;
  props::CheckOutcome fixed_seed, fresh_seed;
  // Outside the implementation's own sequence: which, and the implementation
  // (the subject is then "<implementation>_in_<sequence>"), for the replay.
  std::optional<Sequence> sequence = std::nullopt;
  std::string implementation = {};
};

// A mutation set of analytic and what became of each of its mutants.
struct MutationSetRun {
  std::string name;         // the gate's finding and JUnit case: "analytic mutation set", "analytic (+) mutation set"
  std::string operation;    // "(-)" or "(+)"
  std::string method;       // what ran against each mutant (mutation.md)
  std::string equivalents;  // which of its mutants cannot change a result (mutation.md)
  std::vector<props::MutantVerdict> verdicts;
};

// "(+): 45 of 45 non-equivalent mutants of `analytic` killed, 38 equivalent".
std::string score_line(const MutationSetRun& set);

// What the checks found, before anything is written.
struct ReportRun {
  std::uint64_t fixed_seed = 0, fresh_seed = 0;
  std::vector<props::Subject> subjects;
  std::vector<PropertyRun> property_runs;
  std::vector<MutantRun> mutant_runs;
  std::vector<MutationSetRun> mutation_sets;  // (-)'s and (+)'s; empty when the mutation analysis was skipped
  OracleSample generic, mixed;
  AccuracyBySubject accuracy_by_decade;  // on the mixed sample
  ComposeSample compose_pairs;
  ComposeAccuracyBySubject compose_by_decade;       // of the subjects with their own (+)
  std::vector<props::Subject> sequence_subjects;    // judged outside their implementation's own sequence
  std::size_t sequence_samples = 0;                 // poses and pairs per (implementation, sequence)
  std::vector<SequenceAccuracy> sequence_accuracy;  // of the subjects outside 'xyz', and 'xyz' of those with more

  bool all_properties_hold() const;
  int mutants_rejected() const;  // of mutant_runs
  bool all_mutants_rejected() const { return mutants_rejected() == static_cast<int>(mutant_runs.size()); }
  bool mutation_complete() const;  // no surviving analytic mutant, of (-) or of (+)
  bool pass() const { return all_properties_hold() && all_mutants_rejected() && mutation_complete(); }
};

ReportRun run_checks(const ReportOptions& options);

// What the report shows beside the checks, when the caller has it.
struct ReportExtras {
  std::string verdict_section;            // Markdown after the verdict line, e.g. the gate's summary
  std::map<BenchKey, double> throughput;  // median items/s of this job's benchmark run
};

// Throws OutputError (io/output_file.hpp) naming a file it cannot write.
void write_reports(const ReportRun& run, const ReportOptions& options, const ReportExtras& extras = {});

// run_checks + write_reports: 0 when every property holds on every
// implementation and every listed mutant is rejected, 1 otherwise, 2 when a
// report cannot be written (the message names the file).
int report(const ReportOptions& options);

}  // namespace ominus::verify
