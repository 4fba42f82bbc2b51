#include "io/csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace ominus::csv {
namespace {
std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}
// A field for a message: at most 40 bytes, cut at a character boundary (a
// field can be a megabyte long).
std::string quoted(std::string_view field) {
  constexpr std::size_t kShown = 40;
  std::size_t cut = std::min(field.size(), kShown);
  while (cut < field.size() && cut > 0 && (static_cast<unsigned char>(field[cut]) & 0xc0) == 0x80) --cut;
  std::string text = "'";
  text.append(field.substr(0, cut));
  if (cut == field.size()) return text.append("'");
  return text.append("...' (").append(std::to_string(field.size())).append(" bytes)");
}
std::string_view strip_line_end(std::string_view line) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  return line;
}
}  // namespace

std::vector<std::string_view> split(std::string_view line) {
  line = strip_line_end(line);
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  for (;;) {
    const auto comma = line.find(',', start);
    fields.push_back(
        trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

bool is_blank(std::string_view line) { return trim(strip_line_end(line)).empty(); }

bool parse_number(std::string_view field, double& value, std::string& reason) {
  if (field.empty()) {
    reason = "empty field";
    return false;
  }
  std::string_view digits = field;
  bool negative = false;
  if (digits.front() == '+' || digits.front() == '-') {
    negative = digits.front() == '-';
    digits.remove_prefix(1);
  }
  auto format = std::chars_format::general;
  if (digits.size() > 2 && digits[0] == '0' && (digits[1] == 'x' || digits[1] == 'X')) {
    digits.remove_prefix(2);
    format = std::chars_format::hex;
  }
  // from_chars takes no sign of its own after we strip one: refuse "+-1", "--1".
  if (digits.empty() || digits.front() == '+' || digits.front() == '-') {
    reason = "not a number: " + quoted(field);
    return false;
  }
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value, format);
  if (error == std::errc::result_out_of_range) {
    reason = "out of the range of double: " + quoted(field);
    return false;
  }
  if (error != std::errc() || end != digits.data() + digits.size()) {
    reason = "not a number: " + quoted(field);
    return false;
  }
  if (negative) value = -value;
  return true;
}

void append_number(std::string& out, double v) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, 17);
  out.append(buffer, result.ptr);
}

}  // namespace ominus::csv
