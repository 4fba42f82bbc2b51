// Reads the CSV of `ominus eval` (the dialect of csv.hpp): a header naming
// the columns, then one record a line.  Every line after the header is a
// record, blank (skipped), or a bad line reported with its number and the
// reason; a bad line never costs another line, and a good line is read
// exactly as written.  Needs nothing but the standard library, so that the
// fuzz target (fuzz/) builds it alone.
#pragma once

#include <cstddef>
#include <istream>
#include <string>
#include <string_view>
#include <vector>

namespace ominus::csv {

// Longer lines are bad lines (the rest of such a line is skipped unread).
inline constexpr std::size_t kMaxLineLength = std::size_t{1} << 20;

struct Record {
  long line_number = 0;
  std::vector<double> numbers;                // the wanted columns, in the order asked for
  std::vector<std::string_view> passthrough;  // the other fields, in file order; valid until the next read
};

struct Problem {
  long line_number = 0;  // 0: the input is empty (no header)
  std::string reason;
};

class Reader {
 public:
  Reader(std::istream& in, std::vector<std::string> wanted_columns, std::size_t max_line_length = kMaxLineLength);
  Reader(const Reader&) = delete;  // holds views into its own header line
  Reader& operator=(const Reader&) = delete;

  // The header is the first line that is not blank (a UTF-8 byte-order mark
  // before it is ignored).  False when there is none or it lacks a wanted
  // column (or names one twice).
  bool read_header(Problem& problem);
  // The header's other columns, in file order.
  const std::vector<std::string_view>& passthrough_columns() const { return passthrough_names_; }

  enum class Outcome { record, bad_line, end };
  Outcome next(Record& record, Problem& problem);

 private:
  // The next line into line_, without its '\n'; false at the end of input.
  bool read_line();
  // Why line_ cannot be split into fields (too long, not UTF-8, a control
  // character), or empty; strips a trailing CR from `line`.
  std::string unreadable_reason(std::string_view& line) const;

  std::istream& in_;
  std::vector<std::string> wanted_;
  std::size_t max_line_length_;
  long line_number_ = 0;
  std::string line_, header_line_;
  bool line_too_long_ = false;
  std::vector<std::string_view> passthrough_names_;  // views into header_line_
  std::vector<std::size_t> wanted_fields_, passthrough_fields_;
  std::size_t field_count_ = 0;
};

// Where a line stops being valid UTF-8 without control characters (tab
// allowed): the 0-based byte offset and why, or npos.
std::size_t find_unreadable_byte(std::string_view line, std::string& reason);

}  // namespace ominus::csv
