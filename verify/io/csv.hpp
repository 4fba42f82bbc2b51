// The small CSV dialect of `ominus eval`: one record a line, fields separated
// by commas, no quoting; a trailing CR (CRLF line ends) is ignored.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace ominus::csv {

// Fields of one line, without the line end; surrounding spaces trimmed.
std::vector<std::string_view> split(std::string_view line);

// Parses a decimal or hexadecimal floating-point number ("nan" and "inf" too,
// optional sign).  On failure returns false and says why in `reason`.
bool parse_number(std::string_view field, double& value, std::string& reason);

// Appends v with 17 significant digits (round-trips every double).
void append_number(std::string& out, double v);

// True when the line is empty or only spaces (such lines are skipped).
bool is_blank(std::string_view line);

}  // namespace ominus::csv
