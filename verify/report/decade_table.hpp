// One Markdown table of a measure by decade of the output's distance to lock:
// decades down (with their counts of cases), subjects across.
#pragma once

#include <functional>
#include <map>
#include <ostream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace ominus::verify {

std::string decade_label(int decade);

// measured: (subject, its records keyed by decade); cases: decade -> count;
// cell: the text of one record.  A decade a subject has no record of shows "-".
// heading_level: of the title, for a report whose sections hold several tables.
template <class Record>
void decade_table(std::ostream& md, const std::string& title, const std::string& note,
                  const std::map<int, int, std::greater<>>& cases,
                  const std::vector<std::pair<std::string, std::map<int, Record, std::greater<>>>>& measured,
                  const std::type_identity_t<std::function<std::string(const Record&)>>& cell, int heading_level = 2) {
  md << std::string(heading_level, '#') << " " << title << "\n\n" << note << "\n\n| 1 - \\|a_x\\| | cases |";
  for (const auto& [name, by_decade] : measured) md << " " << name << " |";
  md << "\n|---|---|";
  for (std::size_t i = 0; i < measured.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& [decade, count] : cases) {
    md << "| " << decade_label(decade) << " | " << count << " |";
    for (const auto& [name, r] : measured) {
      const auto it = r.find(decade);
      md << " " << (it == r.end() ? std::string("-") : cell(it->second)) << " |";
    }
    md << "\n";
  }
  md << "\n";
}

}  // namespace ominus::verify
