// The gate's comparisons on made-up numbers: what counts as a regression of
// accuracy, speed or the mutation sets, and what is noise.  (ctest's gate.*
// tests run the whole gate on an injected mutant and on unchanged code.)
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>

#include "gate/baseline.hpp"
#include "gate/bench_results.hpp"
#include "gate/comparability.hpp"
#include "gate/gate_junit.hpp"
#include "gate/gate_markdown.hpp"
#include "gate/judge.hpp"
#include "gate/junit.hpp"
#include "io/output_file.hpp"

namespace ominus::verify {
namespace {

constexpr double u = 0x1p-53;

AccuracyBaseline accuracy_baseline() {
  AccuracyBaseline b;
  b.samples = 1000;
  b.seed = 1;
  b.table[{"analytic", -5}] = {100, 6, 5 * u, 0, 0};
  b.table[{"reference", -5}] = {100, 3e4, 1e-10, 0, 2};
  return b;
}

int regressions(const std::vector<Finding>& findings) {
  return static_cast<int>(std::count_if(findings.begin(), findings.end(),
                                        [](const Finding& f) { return f.kind == Finding::Kind::regression; }));
}

TEST(AccuracyGate, SameNumbersPass) {
  const AccuracyBaseline b = accuracy_baseline();
  EXPECT_EQ(regressions(compare_accuracy(b, b.table)), 0);
}

TEST(AccuracyGate, AFewUlpsMoreIsNoise) {
  AccuracyBaseline b = accuracy_baseline();
  AccuracyTable now = b.table;
  now[{"analytic", -5}].rotation_ulps = 9;         // +3 u
  now[{"analytic", -5}].jacobian_block = 11 * u;   // +6 u
  now[{"reference", -5}].jacobian_block = 1.9e-10; // < 2x
  EXPECT_EQ(regressions(compare_accuracy(b, now)), 0);
}

TEST(AccuracyGate, AWrongJacobianEntryIsARegression) {
  AccuracyBaseline b = accuracy_baseline();
  AccuracyTable now = b.table;
  now[{"analytic", -5}].jacobian_block = 1.4;  // what a flipped sign gives
  const auto findings = compare_accuracy(b, now);
  ASSERT_EQ(regressions(findings), 1);
  EXPECT_NE(findings[0].subject.find("analytic"), std::string::npos);
}

TEST(AccuracyGate, MoreNonFiniteOrSingularResultsAreRegressions) {
  AccuracyBaseline b = accuracy_baseline();
  AccuracyTable now = b.table;
  now[{"analytic", -5}].non_finite = 1;
  now[{"reference", -5}].singular = 3;
  EXPECT_EQ(regressions(compare_accuracy(b, now)), 2);
}

TEST(AccuracyGate, NewRowsAreNotRegressions) {
  AccuracyBaseline b = accuracy_baseline();
  AccuracyTable now = b.table;
  now[{"simd", -5}] = {100, 1, 1e-3, 5, 5};
  const auto findings = compare_accuracy(b, now);
  EXPECT_EQ(regressions(findings), 0);
  EXPECT_EQ(findings.size(), 1u);
}

TEST(AccuracyGate, BaselineRoundTripsThroughCsv) {
  const auto file = std::filesystem::temp_directory_path() / "ominus_gate_test_accuracy.csv";
  const AccuracyBaseline b = accuracy_baseline();
  write_accuracy_csv(file, b.table, b.samples, b.seed);
  const AccuracyBaseline read = read_accuracy_csv(file);
  EXPECT_EQ(read.samples, b.samples);
  EXPECT_EQ(read.seed, b.seed);
  ASSERT_EQ(read.table.size(), b.table.size());
  EXPECT_EQ(read.table.at({"reference", -5}).jacobian_block, 1e-10);
  EXPECT_EQ(read.table.at({"reference", -5}).singular, 2);
}

SpeedBaseline speed_baseline() {
  SpeedBaseline s;
  s.cpu = "a CPU";
  s.ratios[{"paired/analytic/pose+J", 1}] = 1.02;
  s.ratios[{"paired/reference/pose+J", 1}] = 1.85;
  s.runs = 6;
  return s;
}

TEST(SpeedGate, TwentyPercentSlowerIsARegression) {
  const SpeedBaseline b = speed_baseline();
  auto now = b.ratios;
  now[{"paired/analytic/pose+J", 1}] *= 1.2;
  const auto findings = compare_speed(b, now, 0.10);
  ASSERT_EQ(regressions(findings), 1);
  EXPECT_EQ(findings[0].subject, "paired/analytic/pose+J, 1 thread(s)");
}

TEST(SpeedGate, FivePercentIsNoise) {
  const SpeedBaseline b = speed_baseline();
  auto now = b.ratios;
  now[{"paired/analytic/pose+J", 1}] *= 1.05;
  now[{"paired/reference/pose+J", 1}] *= 0.95;
  EXPECT_TRUE(compare_speed(b, now, 0.10).empty());
}

TEST(SpeedGate, RatiosAreTheMediansOfThePairedBenchmarks) {
  const auto file = std::filesystem::temp_directory_path() / "ominus_gate_test_bench.json";
  std::ofstream(file) << R"({"context": {}, "benchmarks": [
    {"name": "paired/a/pose+J/real_time/threads:1_median", "run_name": "paired/a/pose+J/real_time/threads:1",
     "run_type": "aggregate", "aggregate_name": "median", "threads": 1, "time_ratio": 1.25},
    {"name": "paired/a/pose+J/real_time/threads:1_mean", "run_name": "paired/a/pose+J/real_time/threads:1",
     "run_type": "aggregate", "aggregate_name": "mean", "threads": 1, "time_ratio": 3.0},
    {"name": "paired/a/pose+J/min_time:0.200/real_time/threads:2",
     "run_name": "paired/a/pose+J/min_time:0.200/real_time/threads:2",
     "run_type": "iteration", "threads": 2, "time_ratio": 1.5},
    {"name": "inverse/a/pose/real_time/threads:1_median", "run_name": "inverse/a/pose/real_time/threads:1",
     "run_type": "aggregate", "aggregate_name": "median", "threads": 1, "items_per_second": 5.0e6}
  ]})";
  const auto ratios = read_median(file, "time_ratio");
  ASSERT_EQ(ratios.size(), 2u);  // inverse/a has no time_ratio
  EXPECT_DOUBLE_EQ(ratios.at({"paired/a/pose+J", 1}), 1.25);
  EXPECT_DOUBLE_EQ(ratios.at({"paired/a/pose+J", 2}), 1.5);
  EXPECT_DOUBLE_EQ(read_median_throughput(file).at({"inverse/a/pose", 1}), 5.0e6);
}

TEST(SpeedGate, BaselineRoundTripsThroughCsv) {
  const auto file = std::filesystem::temp_directory_path() / "ominus_gate_test_speed.csv";
  write_speed_csv(file, speed_baseline());
  const SpeedBaseline read = read_speed_csv(file);
  EXPECT_EQ(read.cpu, "a CPU");
  EXPECT_EQ(read.ratios, speed_baseline().ratios);
  EXPECT_EQ(read.runs, 6u);
}

InstructionCounts instruction_counts() {
  return {"a CPU",
          "valgrind-3.19.0",
          "avx2",
          "glibc 2.36",
          {{{"analytic", "inverse"}, {4096, 4096 * 1000.0}}, {{"analytic", "compose"}, {4096, 4096 * 1500.0}}}};
}

TEST(InstructionGate, FivePercentMoreIsARegressionOnePercentIsNot) {
  const InstructionCounts b = instruction_counts();
  InstructionCounts now = b;
  now.counts[{"analytic", "inverse"}].instructions *= 1.05;
  now.counts[{"analytic", "compose"}].instructions *= 1.01;
  const auto findings = compare_instructions(b, now, 0.02);
  ASSERT_EQ(findings.size(), 1u);
  EXPECT_EQ(regressions(findings), 1);
  EXPECT_EQ(findings[0].subject, "instructions/analytic/inverse+J");
}

TEST(InstructionGate, FewerAreAnImprovementNewAndOtherPoseCountsAreNotJudged) {
  const InstructionCounts b = instruction_counts();
  InstructionCounts now = b;
  now.counts[{"analytic", "inverse"}].instructions *= 0.9;
  now.counts[{"analytic", "compose"}] = {256, 256 * 3000.0};  // another sample: not comparable
  now.counts[{"simd", "inverse"}] = {4096, 4096 * 700.0};
  const auto findings = compare_instructions(b, now, 0.02);
  ASSERT_EQ(findings.size(), 3u);
  EXPECT_EQ(regressions(findings), 0);
  EXPECT_EQ(findings[0].kind, Finding::Kind::not_judged);  // compose on 256 poses
  EXPECT_NE(findings[0].why_not_judged.find("256 poses"), std::string::npos);
  EXPECT_EQ(findings[1].kind, Finding::Kind::improvement);
  EXPECT_EQ(findings[2].kind, Finding::Kind::unbaselined);  // simd: new
}

TEST(InstructionGate, CountsRoundTripThroughCsv) {
  const auto file = std::filesystem::temp_directory_path() / "ominus_gate_test_instructions.csv";
  write_instructions_csv(file, instruction_counts());
  const InstructionCounts read = read_instructions_csv(file);
  EXPECT_EQ(read.cpu, "a CPU");
  EXPECT_EQ(read.tool, "valgrind-3.19.0");
  EXPECT_EQ(read.simd_level, "avx2");
  EXPECT_EQ(read.libm, "glibc 2.36");
  ASSERT_EQ(read.counts.size(), 2u);
  EXPECT_EQ(read.counts.at({"analytic", "compose"}).poses, 4096u);
  EXPECT_DOUBLE_EQ(read.counts.at({"analytic", "compose"}).per_pose(), 1500.0);
}

props::Subject mutant_named(const std::string& name) {
  props::Subject s;
  s.name = name;
  return s;
}

props::MutantVerdict verdict(const props::Subject& mutant, bool killed, bool equivalent) {
  props::MutantVerdict v;
  v.mutant = &mutant;
  v.killed = killed;
  v.equivalent = equivalent;
  return v;
}

// A mutant of either analytic mutation set, (-) or (+), that no property
// kills and that is not equivalent is a regression of its set; none ran
// (--no-mutation), none is found.
TEST(MutationGate, ASurvivorOfEitherSetIsARegressionOfThatSet) {
  const props::Subject minus = mutant_named("analytic_sign_J11"), plus = mutant_named("analytic_compose_sign_J1_11"),
                       zero = mutant_named("analytic_compose_sign_J1_12");
  ReportRun run;
  EXPECT_TRUE(mutation_findings(run).empty());
  run.mutation_sets = {{"analytic mutation set", "(-)", "", "", {verdict(minus, true, false)}},
                       {"analytic (+) mutation set", "(+)", "", "", {verdict(zero, false, true)}}};
  EXPECT_TRUE(mutation_findings(run).empty());
  run.mutation_sets[1].verdicts.push_back(verdict(plus, false, false));
  const std::vector<Finding> findings = mutation_findings(run);
  ASSERT_EQ(findings.size(), 1u);
  EXPECT_EQ(regressions(findings), 1);
  EXPECT_EQ(findings[0].subject, "analytic (+) mutation set");
  EXPECT_NE(findings[0].what.find("analytic_compose_sign_J1_11"), std::string::npos);
}

// The watch on the peers: a verdict that flips or a size that moves by more
// than 2x is reported, either way; a size within 2x is not; it round-trips.
TEST(PeerWatch, ChangesAreReportedBothWays) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  WatchTable was, now;
  was[{"tf2_transform", "inverse_matches_oracle"}] = {false, nan};
  was[{"tf2_transform", "max rotation error on generic poses [u]"}] = {true, 6};
  was[{"kdl_frame", "singularity_contract"}] = {true, nan};
  now = was;
  EXPECT_TRUE(compare_watch(was, now).empty());
  now[{"tf2_transform", "max rotation error on generic poses [u]"}] = {true, 11};  // within 2x: noise
  EXPECT_TRUE(compare_watch(was, now).empty());
  now[{"tf2_transform", "inverse_matches_oracle"}] = {true, nan};  // a library update fixed it
  now[{"kdl_frame", "singularity_contract"}] = {false, nan};       // ... and broke another
  now[{"tf2_transform", "max rotation error on generic poses [u]"}] = {true, 600};
  const std::vector<Finding> changes = compare_watch(was, now);
  ASSERT_EQ(changes.size(), 3u);
  int better = 0, worse = 0;
  for (const Finding& f : changes) (f.kind == Finding::Kind::improvement ? better : worse) += 1;
  EXPECT_EQ(better, 1);
  EXPECT_EQ(worse, 2);

  const std::filesystem::path file = std::filesystem::temp_directory_path() / "ominus-watch-test" / "peers.csv";
  write_watch_csv(file, now);
  const WatchTable read = read_watch_csv(file);
  EXPECT_TRUE(compare_watch(now, read).empty());
  EXPECT_EQ(read.size(), now.size());
}

// Which measurements of another machine the gate can judge: ratios only on
// the CPU model that recorded them; counts wherever the SIMD level and the
// libm match, whatever the CPU's name.
TEST(Comparability, CountsFollowTheCodePathsNotTheCpuName) {
  const InstructionCounts b = instruction_counts();
  InstructionCounts other_cpu = b;
  other_cpu.cpu = "another CPU";
  EXPECT_EQ(why_instructions_not_judged(b, other_cpu), "");
  InstructionCounts other_level = b;
  other_level.simd_level = "avx512";
  EXPECT_NE(why_instructions_not_judged(b, other_level).find("SIMD level avx512"), std::string::npos);
  InstructionCounts other_libm = b;
  other_libm.libm = "glibc 2.41";
  EXPECT_NE(why_instructions_not_judged(b, other_libm).find("glibc 2.41"), std::string::npos);
  // A baseline from before the libm was recorded: judged on its own CPU only.
  InstructionCounts old = b;
  old.libm.clear();
  EXPECT_EQ(why_instructions_not_judged(old, b), "");
  EXPECT_NE(why_instructions_not_judged(old, other_cpu), "");
  EXPECT_EQ(why_speed_not_judged(speed_baseline(), "a CPU"), "");
  EXPECT_NE(why_speed_not_judged(speed_baseline(), "another CPU").find("another CPU"), std::string::npos);
}

// A gate run whose speed and instruction baselines come from another machine.
struct ForeignBaseline {
  ReportRun run;
  AccuracyTable accuracy;
  GateInputs inputs;
  GateOptions options;
  ForeignBaseline(const std::string& cpu, const std::string& simd_level) {
    inputs.cpu = "this CPU";
    inputs.speed_baseline = speed_baseline();
    inputs.speed_baseline.cpu = cpu;
    inputs.speed_baseline.ratios[{"paired/kinematic/pose+J", 1}] = 1.3;  // unchanged
    inputs.speed = inputs.speed_baseline.ratios;
    inputs.speed[{"paired/analytic/pose+J", 1}] *= 1.5;    // slower
    inputs.speed[{"paired/reference/pose+J", 1}] *= 0.5;   // faster
    inputs.instruction_baseline = instruction_counts();
    inputs.instruction_baseline.cpu = cpu;
    inputs.instruction_baseline.simd_level = simd_level;
    inputs.instructions = instruction_counts();
    inputs.instructions.cpu = "this CPU";
    inputs.instructions.counts[{"analytic", "inverse"}].instructions *= 1.5;
    inputs.instructions.counts[{"analytic", "compose"}].instructions *= 0.5;
    options.bench_json = "bench.json";
    options.instructions_csv = "instructions.csv";
  }
};

int count(const std::vector<Finding>& findings, Finding::Kind kind) {
  return static_cast<int>(
      std::count_if(findings.begin(), findings.end(), [&](const Finding& f) { return f.kind == kind; }));
}

TEST(GateJudge, ChangesMeasuredOnAnotherCpuAndLevelAreNotJudgedNeverImprovements) {
  const ForeignBaseline g("another CPU", "sse2");
  const Judgement j = judge(g.run, g.accuracy, g.inputs, g.options);
  EXPECT_EQ(count(j.findings, Finding::Kind::regression), 0);
  EXPECT_EQ(count(j.findings, Finding::Kind::improvement), 0);
  EXPECT_EQ(count(j.findings, Finding::Kind::not_judged), 4);  // two ratios, two counts
  for (const Finding& f : j.findings) EXPECT_FALSE(f.why_not_judged.empty()) << f.subject;
  EXPECT_NE(j.speed_not_judged.find("another CPU"), std::string::npos);
  EXPECT_NE(j.instructions_not_judged.find("sse2"), std::string::npos);

  const std::string md = gate_markdown(g.run, g.accuracy, g.inputs, g.options, j);
  EXPECT_EQ(md.find("Improvements"), std::string::npos) << md;
  const auto not_judged = md.find("### Not judged");
  ASSERT_NE(not_judged, std::string::npos) << md;
  EXPECT_NE(md.find("| paired/analytic/pose+J, 1 thread(s) |", not_judged), std::string::npos) << md;
  EXPECT_NE(md.find("| instructions/analytic/inverse+J |", not_judged), std::string::npos) << md;
  EXPECT_NE(gate_summary(j).find("4 finding(s) not judged"), std::string::npos);
}

TEST(GateJudge, CountsFromAnotherCpuAtTheSameLevelAndLibmAreJudged) {
  const ForeignBaseline g("another CPU", "avx2");
  const Judgement j = judge(g.run, g.accuracy, g.inputs, g.options);
  EXPECT_EQ(j.instructions_not_judged, "");
  int count_regressions = 0, count_improvements = 0;
  for (const Finding& f : j.findings) {
    if (f.subject.starts_with("instructions/")) {
      count_regressions += f.kind == Finding::Kind::regression;
      count_improvements += f.kind == Finding::Kind::improvement;
    } else {
      EXPECT_EQ(f.kind, Finding::Kind::not_judged) << f.subject;  // the ratios still need the same CPU
    }
  }
  EXPECT_EQ(count_regressions, 1);
  EXPECT_EQ(count_improvements, 1);
}

// JUnit: a check the gate did not judge is a skipped case with the reason,
// never a pass or a failure.
TEST(GateJunit, NotJudgedChecksAreSkippedWithTheReason) {
  const ForeignBaseline g("another CPU", "sse2");
  const Judgement j = judge(g.run, g.accuracy, g.inputs, g.options);
  const std::vector<JunitSuite> suites = gate_junit_suites(g.run, g.accuracy, g.inputs, g.options, j);
  int skipped = 0;
  for (const JunitSuite& suite : suites)
    for (const JunitCase& c : suite.cases) {
      EXPECT_FALSE(c.failure) << c.name;
      if (suite.name == "speed" || suite.name == "instructions") {
        ASSERT_TRUE(c.skipped) << c.name;
        EXPECT_FALSE(c.skipped->empty()) << c.name;
        ++skipped;
      }
    }
  EXPECT_EQ(skipped, 5);  // the unchanged ratio too: nothing on this CPU is judged
  const std::string xml = junit_xml("ominus.gate", suites);
  EXPECT_NE(xml.find("name=\"speed\" tests=\"3\" failures=\"0\" errors=\"0\" skipped=\"3\""), std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<skipped message=\"ratios measured on another CPU"), std::string::npos) << xml;
}

// A CI system tracks a test by its name: the fresh seed is in the suite's
// properties and in the failure, never in a name.
TEST(GateJunit, PropertyNamesCarryNoSeed) {
  ReportRun run;
  run.fixed_seed = 1;
  run.fresh_seed = 2220218477066386014u;
  props::CheckOutcome passed{true, 30, "p/analytic", "OK", "", ""};
  props::CheckOutcome failed{false, 3, "p/analytic", "Falsifiable", "x", ""};
  run.property_runs.push_back({&props::properties()[0], "analytic", passed, failed});
  const GateInputs inputs;
  const GateOptions options;
  const std::vector<JunitSuite> suites = gate_junit_suites(run, {}, inputs, options, judge(run, {}, inputs, options));
  ASSERT_EQ(suites[0].name, "properties");
  ASSERT_EQ(suites[0].cases.size(), 2u);
  const std::string name(props::properties()[0].name);
  EXPECT_EQ(suites[0].cases[0].name, name + "__analytic (fixed seed)");
  EXPECT_EQ(suites[0].cases[1].name, name + "__analytic (fresh seed)");
  ASSERT_TRUE(suites[0].cases[1].failure);
  EXPECT_NE(suites[0].cases[1].failure->message.find("seed 2220218477066386014"), std::string::npos);
  const auto& p = suites[0].properties;
  EXPECT_NE(std::find(p.begin(), p.end(), std::pair<std::string, std::string>{"fresh_seed", "2220218477066386014"}),
            p.end());
}

// A file that cannot be written is an error that names it (a path under a
// regular file fails for root too).
TEST(OutputFile, AnUnwritablePathThrowsNamingIt) {
  const auto dir = std::filesystem::temp_directory_path() / "ominus-output-file-test";
  std::filesystem::create_directories(dir);
  write_output_file(dir / "afile", "text");
  const auto path = dir / "afile" / "sub" / "gate.md";
  try {
    write_output_file(path, "text");
    FAIL() << "wrote under a regular file";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "afile" / "sub").string()), std::string::npos) << e.what();
  }
  EXPECT_THROW(write_junit(path, "ominus.gate", {}), OutputError);
  EXPECT_THROW(write_speed_csv(path, speed_baseline()), OutputError);
}

}  // namespace
}  // namespace ominus::verify
