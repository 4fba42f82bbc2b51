#include "io/csv_reader.hpp"

#include <cstdio>

#include "io/csv.hpp"

namespace ominus::csv {
namespace {

std::string hex_byte(unsigned char byte) {
  char text[8];
  std::snprintf(text, sizeof text, "0x%02x", byte);
  return text;
}

// Length of the UTF-8 sequence starting at s[i] (RFC 3629: no overlong forms,
// no surrogates, nothing above U+10FFFF), or 0 if it is not one.
std::size_t utf8_sequence_length(std::string_view s, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char lead = byte(i);
  if (lead < 0x80) return 1;
  std::size_t length = 0;
  unsigned char low = 0x80, high = 0xbf;  // the range of the second byte
  if (lead >= 0xc2 && lead <= 0xdf) {
    length = 2;
  } else if (lead >= 0xe0 && lead <= 0xef) {
    length = 3;
    if (lead == 0xe0) low = 0xa0;
    if (lead == 0xed) high = 0x9f;
  } else if (lead >= 0xf0 && lead <= 0xf4) {
    length = 4;
    if (lead == 0xf0) low = 0x90;
    if (lead == 0xf4) high = 0x8f;
  } else {
    return 0;
  }
  if (i + length > s.size() || byte(i + 1) < low || byte(i + 1) > high) return 0;
  for (std::size_t k = 2; k < length; ++k)
    if (byte(i + k) < 0x80 || byte(i + k) > 0xbf) return 0;
  return length;
}

bool all_numbers(const std::vector<std::string_view>& fields) {
  double value = 0;
  std::string reason;
  for (std::string_view f : fields)
    if (!parse_number(f, value, reason)) return false;
  return true;
}

}  // namespace

std::size_t find_unreadable_byte(std::string_view line, std::string& reason) {
  for (std::size_t i = 0; i < line.size();) {
    const auto byte = static_cast<unsigned char>(line[i]);
    if ((byte < 0x20 && byte != '\t') || byte == 0x7f) {
      reason = "control character " + hex_byte(byte);
      return i;
    }
    const std::size_t length = utf8_sequence_length(line, i);
    if (length == 0) {
      reason = "not UTF-8 (byte " + hex_byte(byte) + ")";
      return i;
    }
    i += length;
  }
  return std::string_view::npos;
}

Reader::Reader(std::istream& in, std::vector<std::string> wanted_columns, std::size_t max_line_length)
    : in_(in), wanted_(std::move(wanted_columns)), max_line_length_(max_line_length) {}

bool Reader::read_line() {
  line_.clear();
  line_too_long_ = false;
  std::streambuf* buffer = in_.rdbuf();
  if (buffer == nullptr) return false;
  int c = buffer->sbumpc();
  if (c == std::char_traits<char>::eof()) return false;
  ++line_number_;
  for (; c != std::char_traits<char>::eof() && c != '\n'; c = buffer->sbumpc()) {
    if (line_.size() < max_line_length_)
      line_.push_back(static_cast<char>(c));
    else
      line_too_long_ = true;  // the rest is skipped, not stored
  }
  return true;
}

std::string Reader::unreadable_reason(std::string_view& line) const {
  if (line_too_long_) return "line longer than " + std::to_string(max_line_length_) + " bytes";
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);  // CRLF line ends
  std::string reason;
  const std::size_t at = find_unreadable_byte(line, reason);
  if (at == std::string_view::npos) return {};
  return reason + " at byte " + std::to_string(at + 1);
}

bool Reader::read_header(Problem& problem) {
  std::vector<std::string_view> header;
  while (read_line()) {
    header_line_ = std::move(line_);
    std::string_view line = header_line_;
    if (line_number_ == 1 && line.starts_with("\xef\xbb\xbf")) line.remove_prefix(3);  // byte-order mark
    if (const std::string reason = unreadable_reason(line); !reason.empty()) {
      problem = {line_number_, "bad header: " + reason};
      return false;
    }
    if (!is_blank(line)) {
      header = split(line);
      break;
    }
  }
  if (header.empty()) {
    problem = {0, "empty input"};
    return false;
  }
  field_count_ = header.size();
  wanted_fields_.assign(wanted_.size(), field_count_);
  for (std::size_t f = 0; f < header.size(); ++f) {
    bool is_wanted = false;
    for (std::size_t w = 0; w < wanted_.size(); ++w) {
      if (header[f] != wanted_[w]) continue;
      if (wanted_fields_[w] != field_count_) {
        problem = {line_number_, "bad header: column '" + wanted_[w] + "' appears twice"};
        return false;
      }
      wanted_fields_[w] = f;
      is_wanted = true;
    }
    if (!is_wanted) {
      passthrough_fields_.push_back(f);
      passthrough_names_.push_back(header[f]);
    }
  }
  for (std::size_t w = 0; w < wanted_.size(); ++w)
    if (wanted_fields_[w] == field_count_) {
      problem = {line_number_, all_numbers(header) ? "no header: the first line holds numbers, not column names"
                                                   : "bad header: missing column '" + wanted_[w] + "'"};
      return false;
    }
  return true;
}

Reader::Outcome Reader::next(Record& record, Problem& problem) {
  while (read_line()) {
    std::string_view line = line_;
    const auto bad = [&](std::string reason) {
      problem = {line_number_, std::move(reason)};
      return Outcome::bad_line;
    };
    if (std::string reason = unreadable_reason(line); !reason.empty()) return bad(std::move(reason));
    if (is_blank(line)) continue;
    const std::vector<std::string_view> fields = split(line);
    if (fields.size() != field_count_)
      return bad("expected " + std::to_string(field_count_) + " fields, found " + std::to_string(fields.size()));
    record.line_number = line_number_;
    record.numbers.resize(wanted_.size());
    for (std::size_t w = 0; w < wanted_.size(); ++w) {
      std::string reason;
      if (!parse_number(fields[wanted_fields_[w]], record.numbers[w], reason))
        return bad("column '" + wanted_[w] + "': " + reason);
    }
    record.passthrough.clear();
    for (std::size_t f : passthrough_fields_) record.passthrough.push_back(fields[f]);
    return Outcome::record;
  }
  return Outcome::end;
}

}  // namespace ominus::csv
