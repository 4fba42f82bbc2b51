// libFuzzer target over the CSV reader of `ominus eval` (verify/io/csv_reader.hpp),
// built with ASan and UBSan by the `fuzz` preset.  Any crash, sanitizer
// report or broken invariant (a trap) is a finding:
//  - every outcome's line number lies in the input and they increase;
//  - a record holds one number per wanted column and one field per other one;
//  - a reason is non-empty, short and printable.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "io/csv_reader.hpp"

namespace {

void require(bool condition) {
  if (!condition) __builtin_trap();
}

bool is_clear(const std::string& reason) {
  std::string why;
  return !reason.empty() && reason.size() < 200 && ominus::csv::find_unreadable_byte(reason, why) == std::string::npos;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  long lines = 1;
  for (char c : text) lines += c == '\n';
  std::istringstream in(text);
  // A short line limit, so that inputs of a few kilobytes reach it.
  ominus::csv::Reader reader(in, {"x", "y", "z", "psi", "theta", "phi"}, 256);
  ominus::csv::Problem problem;
  if (!reader.read_header(problem)) {
    require(is_clear(problem.reason));
    require(problem.line_number >= 0 && problem.line_number <= lines);
    return 0;
  }
  const std::size_t passthrough = reader.passthrough_columns().size();
  ominus::csv::Record record;
  long last = 0;
  for (ominus::csv::Reader::Outcome outcome;
       (outcome = reader.next(record, problem)) != ominus::csv::Reader::Outcome::end;) {
    const long line = outcome == ominus::csv::Reader::Outcome::record ? record.line_number : problem.line_number;
    require(line > last && line <= lines);
    last = line;
    if (outcome == ominus::csv::Reader::Outcome::record) {
      require(record.numbers.size() == 6);
      require(record.passthrough.size() == passthrough);
    } else {
      require(is_clear(problem.reason));
    }
  }
  return 0;
}
