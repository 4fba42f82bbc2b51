// The committed baseline the gate compares a run with (reports/baseline/):
// accuracy per implementation and decade of distance to gimbal lock (of (-)t,
// and of (+) as "NAME (+)"), speed as the time ratios of the paired
// benchmarks, and instructions per pose counted under valgrind.  Both are plain CSV so that a change to them reads
// as a diff in review.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "report/accuracy.hpp"
#include "report/compose_accuracy.hpp"
#include "gate/bench_results.hpp"
#include "gate/finding.hpp"

namespace ominus::verify {

// What the gate keeps of one implementation's accuracy in one decade.
struct AccuracyRecord {
  int cases = 0;
  double rotation_ulps = 0;   // max geodesic rotation error of the pose, in u
  double jacobian_block = 0;  // max Jacobian error by output block (relative)
  int non_finite = 0;
  int singular = 0;
};
using AccuracyTable = std::map<std::pair<std::string, int>, AccuracyRecord>;  // (implementation, decade)

AccuracyTable accuracy_table(const std::vector<std::pair<std::string, AccuracyByDecade>>& measured);
// The cells of (+), as those of an implementation named "NAME (+)" (J: the
// worse of J1 and J2), for the same table and file.
AccuracyTable compose_accuracy_table(const ComposeAccuracyBySubject& measured);
inline std::string compose_cell_name(const std::string& implementation) { return implementation + " (+)"; }
void write_accuracy_csv(const std::filesystem::path& file, const AccuracyTable& table, std::size_t samples,
                        std::uint64_t seed);
struct AccuracyBaseline {
  std::size_t samples = 0;
  std::uint64_t seed = 0;
  AccuracyTable table;
};
AccuracyBaseline read_accuracy_csv(const std::filesystem::path& file);

struct SpeedBaseline {
  std::string cpu;  // ratios are compared only on the CPU they were measured on
  std::map<BenchKey, double> ratios;
  std::size_t runs = 1;  // each ratio the highest of this many runs
};
void write_speed_csv(const std::filesystem::path& file, const SpeedBaseline& speed);
SpeedBaseline read_speed_csv(const std::filesystem::path& file);

// Instructions per pose of each implementation's (-)t with J ("inverse") and
// (+) with J1, J2 ("compose"), counted by callgrind over a fixed set of
// poses (bench/instruction_counts.sh): the same on every run of the same
// binary, however loaded the machine.  The measured run and the baseline
// share this format.
struct InstructionCount {
  std::size_t poses = 0;  // the per-pose count depends on which poses: compared only at equal counts
  double instructions = 0;
  double per_pose() const { return instructions / static_cast<double>(poses); }
};
struct InstructionCounts {
  std::string cpu;   // the CPU's model name, as recorded
  std::string tool;  // "valgrind-3.19.0"
  // What decides the code paths counted (gate/comparability.hpp): the SIMD
  // level the dispatch chose, and the libm ("glibc 2.36"; empty in a file
  // that does not record it).
  std::string simd_level;
  std::string libm;
  std::map<std::pair<std::string, std::string>, InstructionCount> counts;  // (implementation, operation)
};
void write_instructions_csv(const std::filesystem::path& file, const InstructionCounts& counts);
InstructionCounts read_instructions_csv(const std::filesystem::path& file);
// "instructions/analytic/inverse+J": the subject of a count in findings and JUnit.
std::string instruction_subject(const std::string& implementation, const std::string& operation);

// What the gate watches and reports as information, never as a failure: a
// peer's verdict on each property and the size of its errors, so that an
// upgrade of another library (a Debian update of tf2 or MRPT) shows up.
struct WatchRecord {
  bool passed = true;
  double size = 0;  // an error's size where the check has one, else NaN
};
using WatchTable = std::map<std::pair<std::string, std::string>, WatchRecord>;  // (subject, check)
void write_watch_csv(const std::filesystem::path& file, const WatchTable& table);
WatchTable read_watch_csv(const std::filesystem::path& file);
// A verdict that changed (fixed, or now failing), a size that moved by more
// than a factor 2 either way, and checks new or gone: improvement for the
// better, regression for the worse, unbaselined for the new; for people to
// read, not to fail on.
std::vector<Finding> compare_watch(const WatchTable& baseline, const WatchTable& current);

// The name of an accuracy cell in findings (Markdown: the bars escaped).
std::string decade_name(const std::string& implementation, int decade);

// Accuracy: a regression when an error exceeds twice its baseline (and the
// baseline by more than a few u), or when more results are non-finite or
// singular.  `current` must come from a sample no larger than the baseline's,
// drawn with the same seed (samples are prefixes of one another).
std::vector<Finding> compare_accuracy(const AccuracyBaseline& baseline, const AccuracyTable& current);

// Speed: a regression when a time ratio grew by more than `tolerance`
// (0.10 = 10 %) over its baseline.
std::vector<Finding> compare_speed(const SpeedBaseline& baseline, const std::map<BenchKey, double>& current,
                                   double tolerance);

// Instructions: a regression when a count per pose grew by more than
// `tolerance` (0.02 = 2 %), an improvement when it fell by more; a count on
// another number of poses than its baseline's is not judged (a per-pose
// count depends on which poses).
std::vector<Finding> compare_instructions(const InstructionCounts& baseline, const InstructionCounts& current,
                                          double tolerance);

}  // namespace ominus::verify
