#include "gate/baseline.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "io/csv.hpp"
#include "io/output_file.hpp"
#include "report/report_format.hpp"

namespace ominus::verify {
namespace {

constexpr double kUnitRoundoff = 0x1p-53;

// Metadata lines "# key=value" ahead of the CSV header.
struct CsvFile {
  std::map<std::string, std::string> meta;
  std::vector<std::vector<std::string>> rows;  // without the header
};

CsvFile read_csv(const std::filesystem::path& file, std::size_t columns) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string() + " (`ominus gate --update-baseline` records one)");
  CsvFile csv;
  bool header = true;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (csv::is_blank(line)) continue;
    if (line.starts_with("# ")) {
      const auto eq = line.find('=');
      if (eq != std::string::npos) csv.meta[line.substr(2, eq - 2)] = line.substr(eq + 1);
      continue;
    }
    if (std::exchange(header, false)) continue;
    std::vector<std::string> fields;
    for (std::string_view f : csv::split(line)) fields.emplace_back(f);
    if (fields.size() != columns)
      throw std::runtime_error(file.string() + ":" + std::to_string(number) + ": expected " + std::to_string(columns) +
                               " fields");
    csv.rows.push_back(std::move(fields));
  }
  return csv;
}

double number(const std::string& field) {
  double v = 0;
  std::string reason;
  if (!csv::parse_number(field, v, reason)) throw std::runtime_error("baseline: '" + field + "': " + reason);
  return v;
}


std::string both(const std::string& what, double baseline, double current) {
  return what + " " + sci(baseline) + " -> " + sci(current);
}

// A measure that should not grow: a regression when it grew by more than
// `tolerance` (relative), an improvement when it fell by as much.
// Values with `digits` decimals, the change with `percent_digits`.
void judge_change(std::vector<Finding>& findings, const std::string& subject, const std::string& measure, double was,
                  double now, int digits, int percent_digits, double tolerance) {
  const double change = now / was - 1;
  std::ostringstream what;
  what << measure << " " << fixed(was, digits) << " -> " << fixed(now, digits) << " (" << (change >= 0 ? "+" : "")
       << fixed(100 * change, percent_digits) << " %)";
  if (change > tolerance)
    findings.push_back({Finding::Kind::regression, subject, what.str()});
  else if (change < -tolerance)
    findings.push_back({Finding::Kind::improvement, subject, what.str()});
}

}  // namespace

std::string decade_name(const std::string& implementation, int decade) {
  return implementation + ", 1 - \\|a_x\\| decade 1e" + std::to_string(decade);
}

AccuracyTable accuracy_table(const std::vector<std::pair<std::string, AccuracyByDecade>>& measured) {
  AccuracyTable table;
  for (const auto& [name, by_decade] : measured)
    for (const auto& [decade, a] : by_decade)
      table[{name, decade}] = {a.cases, a.max_rotation_ulps, a.max_jacobian_block, a.non_finite, a.singular};
  return table;
}

AccuracyTable compose_accuracy_table(const ComposeAccuracyBySubject& measured) {
  AccuracyTable table;
  for (const auto& [name, by_decade] : measured)
    for (const auto& [decade, a] : by_decade)
      table[{compose_cell_name(name), decade}] = {a.cases, a.max_rotation_ulps, std::max(a.max_J1_block, a.max_J2_block),
                                                  a.non_finite, a.singular};
  return table;
}

void write_accuracy_csv(const std::filesystem::path& file, const AccuracyTable& table, std::size_t samples,
                        std::uint64_t seed) {
  OutputFile out(file);
  out << "# samples=" << samples << "\n# seed=" << seed << "\n"
      << "implementation,decade,cases,rotation_ulps,jacobian_block,non_finite,singular\n";
  for (const auto& [key, r] : table) {
    std::string line = key.first + "," + std::to_string(key.second) + "," + std::to_string(r.cases) + ",";
    csv::append_number(line, r.rotation_ulps);
    line += ',';
    csv::append_number(line, r.jacobian_block);
    out << line << "," << r.non_finite << "," << r.singular << "\n";
  }
  out.close();
}

AccuracyBaseline read_accuracy_csv(const std::filesystem::path& file) {
  const CsvFile csv = read_csv(file, 7);
  AccuracyBaseline b;
  b.samples = static_cast<std::size_t>(number(csv.meta.at("samples")));
  b.seed = static_cast<std::uint64_t>(number(csv.meta.at("seed")));
  for (const auto& f : csv.rows)
    b.table[{f[0], static_cast<int>(number(f[1]))}] = {static_cast<int>(number(f[2])), number(f[3]), number(f[4]),
                                                       static_cast<int>(number(f[5])), static_cast<int>(number(f[6]))};
  return b;
}

void write_speed_csv(const std::filesystem::path& file, const SpeedBaseline& speed) {
  OutputFile out(file);
  out << "# cpu=" << speed.cpu << "\n# runs=" << speed.runs << "\nbenchmark,threads,time_ratio\n";
  for (const auto& [key, ratio] : speed.ratios) {
    std::string line = key.name + "," + std::to_string(key.threads) + ",";
    csv::append_number(line, ratio);
    out << line << "\n";
  }
  out.close();
}

SpeedBaseline read_speed_csv(const std::filesystem::path& file) {
  const CsvFile csv = read_csv(file, 3);
  SpeedBaseline s;
  s.cpu = csv.meta.count("cpu") ? csv.meta.at("cpu") : "";
  s.runs = csv.meta.count("runs") ? static_cast<std::size_t>(number(csv.meta.at("runs"))) : 1;
  for (const auto& f : csv.rows) s.ratios[{f[0], static_cast<int>(number(f[1]))}] = number(f[2]);
  return s;
}

void write_instructions_csv(const std::filesystem::path& file, const InstructionCounts& counts) {
  OutputFile out(file);
  out << "# cpu=" << counts.cpu << "\n# tool=" << counts.tool << "\n# simd_level=" << counts.simd_level;
  if (!counts.libm.empty()) out << "\n# libm=" << counts.libm;
  out << "\nimplementation,operation,poses,instructions,instructions_per_pose\n";
  for (const auto& [key, count] : counts.counts) {
    std::string line = key.first + "," + key.second + "," + std::to_string(count.poses) + ",";
    csv::append_number(line, count.instructions);
    line += ",";
    csv::append_number(line, count.per_pose());
    out << line << "\n";
  }
  out.close();
}

InstructionCounts read_instructions_csv(const std::filesystem::path& file) {
  const CsvFile csv = read_csv(file, 5);
  const auto meta = [&](const std::string& key) { return csv.meta.count(key) ? csv.meta.at(key) : ""; };
  InstructionCounts counts{meta("cpu"), meta("tool"), meta("simd_level"), meta("libm"), {}};
  for (const auto& f : csv.rows) {
    const double poses = number(f[2]);
    if (!(poses >= 1)) throw std::runtime_error(file.string() + ": " + f[0] + " " + f[1] + ": no poses");
    counts.counts[{f[0], f[1]}] = {static_cast<std::size_t>(poses), number(f[3])};
  }
  return counts;
}

std::string instruction_subject(const std::string& implementation, const std::string& operation) {
  return "instructions/" + implementation + "/" + operation + (operation == "compose" ? "+J1,J2" : "+J");
}

std::vector<Finding> compare_accuracy(const AccuracyBaseline& baseline, const AccuracyTable& current) {
  std::vector<Finding> findings;
  for (const auto& [key, now] : current) {
    const std::string subject = decade_name(key.first, key.second);
    const auto it = baseline.table.find(key);
    if (it == baseline.table.end()) {
      findings.push_back({Finding::Kind::unbaselined, subject, "no baseline"});
      continue;
    }
    const AccuracyRecord& was = it->second;
    // Twice the baseline: a real change of formula moves errors by orders of
    // magnitude; another libm or compiler moves them by a few u.
    if (now.rotation_ulps > std::max(2 * was.rotation_ulps, was.rotation_ulps + 4))
      findings.push_back(
          {Finding::Kind::regression, subject, both("rotation error [u]", was.rotation_ulps, now.rotation_ulps)});
    if (now.jacobian_block > std::max(2 * was.jacobian_block, was.jacobian_block + 8 * kUnitRoundoff))
      findings.push_back(
          {Finding::Kind::regression, subject, both("Jacobian error", was.jacobian_block, now.jacobian_block)});
    else if (now.jacobian_block < was.jacobian_block / 4 && was.jacobian_block > 64 * kUnitRoundoff)
      findings.push_back(
          {Finding::Kind::improvement, subject, both("Jacobian error", was.jacobian_block, now.jacobian_block)});
    if (now.non_finite > was.non_finite)
      findings.push_back({Finding::Kind::regression, subject,
                          "non-finite results " + std::to_string(was.non_finite) + " -> " +
                              std::to_string(now.non_finite)});
    if (now.singular > was.singular)
      findings.push_back({Finding::Kind::regression, subject,
                          "singular results " + std::to_string(was.singular) + " -> " + std::to_string(now.singular)});
  }
  return findings;
}

std::vector<Finding> compare_speed(const SpeedBaseline& baseline, const std::map<BenchKey, double>& current,
                                   double tolerance) {
  std::vector<Finding> findings;
  for (const auto& [key, now] : current) {
    const std::string subject = key.name + ", " + std::to_string(key.threads) + " thread(s)";
    const auto it = baseline.ratios.find(key);
    if (it == baseline.ratios.end()) {
      findings.push_back({Finding::Kind::unbaselined, subject, "no baseline"});
      continue;
    }
    judge_change(findings, subject, "time ratio", it->second, now, 3, 1, tolerance);
  }
  return findings;
}

std::vector<Finding> compare_instructions(const InstructionCounts& baseline, const InstructionCounts& current,
                                          double tolerance) {
  std::vector<Finding> findings;
  for (const auto& [key, now] : current.counts) {
    const std::string subject = instruction_subject(key.first, key.second);
    const auto it = baseline.counts.find(key);
    if (it == baseline.counts.end()) {
      findings.push_back({Finding::Kind::unbaselined, subject, "no baseline"});
      continue;
    }
    const InstructionCount& was = it->second;
    if (was.poses != now.poses) {
      findings.push_back({Finding::Kind::not_judged, subject,
                          "instructions per pose " + fixed(was.per_pose(), 1) + " -> " + fixed(now.per_pose(), 1),
                          "counted on " + std::to_string(now.poses) + " poses, the baseline on " +
                              std::to_string(was.poses) + ": a per-pose count depends on which poses"});
      continue;
    }
    judge_change(findings, subject, "instructions per pose", was.per_pose(), now.per_pose(), 1, 2, tolerance);
  }
  return findings;
}

void write_watch_csv(const std::filesystem::path& file, const WatchTable& table) {
  OutputFile out(file);
  out << "subject,check,passed,size\n";
  for (const auto& [key, record] : table) {
    if ((key.first + key.second).find_first_of(",\n") != std::string::npos)
      throw std::invalid_argument("a watched name holds a comma or a line end: " + key.first + ", " + key.second);
    std::string line = key.first + "," + key.second + "," + (record.passed ? "1" : "0") + ",";
    csv::append_number(line, record.size);
    out << line << "\n";
  }
  out.close();
}

WatchTable read_watch_csv(const std::filesystem::path& file) {
  WatchTable table;
  for (const auto& f : read_csv(file, 4).rows) table[{f[0], f[1]}] = {f[2] == "1", number(f[3])};
  return table;
}

std::vector<Finding> compare_watch(const WatchTable& baseline, const WatchTable& current) {
  std::vector<Finding> findings;
  for (const auto& [key, now] : current) {
    const std::string subject = key.first + ", " + key.second;
    const auto it = baseline.find(key);
    if (it == baseline.end()) {
      findings.push_back({Finding::Kind::unbaselined, subject, now.passed ? "new: passes" : "new: fails"});
      continue;
    }
    const WatchRecord& was = it->second;
    if (was.passed != now.passed)
      findings.push_back({now.passed ? Finding::Kind::improvement : Finding::Kind::regression, subject,
                          now.passed ? "fixed: failed in the baseline, passes now" : "now fails: passed in the baseline"});
    if (std::isfinite(was.size) && std::isfinite(now.size) && (now.size > 2 * was.size || now.size < was.size / 2))
      findings.push_back({now.size > was.size ? Finding::Kind::regression : Finding::Kind::improvement, subject,
                          both("size", was.size, now.size)});
  }
  for (const auto& [key, was] : baseline)
    if (!current.count(key))
      findings.push_back({Finding::Kind::improvement, key.first + ", " + key.second, "gone: not measured any more"});
  return findings;
}

}  // namespace ominus::verify
