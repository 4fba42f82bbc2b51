#include "gate/junit.hpp"

#include <sstream>

#include "io/output_file.hpp"

namespace ominus::verify {
namespace {

// Text and attribute values: the five entities, and the control characters
// XML 1.0 does not allow at all (a counterexample is printed text, but a
// property's log could hold anything) as '?'.
std::string escaped(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t' && c != '\r')
          out += '?';
        else
          out += c;
    }
  }
  return out;
}

int failures(const JunitSuite& suite) {
  int n = 0;
  for (const JunitCase& c : suite.cases) n += c.failure.has_value();
  return n;
}

int skipped(const JunitSuite& suite) {
  int n = 0;
  for (const JunitCase& c : suite.cases) n += !c.failure && c.skipped;
  return n;
}

}  // namespace

std::string junit_xml(const std::string& name, const std::vector<JunitSuite>& suites) {
  int tests = 0, failed = 0;
  for (const JunitSuite& s : suites) tests += static_cast<int>(s.cases.size()), failed += failures(s);
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<testsuites name=\"" << escaped(name) << "\" tests=\"" << tests << "\" failures=\"" << failed
      << "\" errors=\"0\">\n";
  for (const JunitSuite& s : suites) {
    xml << "  <testsuite name=\"" << escaped(s.name) << "\" tests=\"" << s.cases.size() << "\" failures=\""
        << failures(s) << "\" errors=\"0\" skipped=\"" << skipped(s) << "\">\n";
    if (!s.properties.empty()) {
      xml << "    <properties>\n";
      for (const auto& [key, value] : s.properties)
        xml << "      <property name=\"" << escaped(key) << "\" value=\"" << escaped(value) << "\"/>\n";
      xml << "    </properties>\n";
    }
    for (const JunitCase& c : s.cases) {
      xml << "    <testcase classname=\"" << escaped(name + "." + s.name) << "\" name=\"" << escaped(c.name)
          << "\" time=\"" << c.seconds << "\"";
      if (!c.failure && !c.skipped) {
        xml << "/>\n";
        continue;
      }
      if (!c.failure) {
        xml << ">\n      <skipped message=\"" << escaped(*c.skipped) << "\"/>\n    </testcase>\n";
        continue;
      }
      xml << ">\n      <failure message=\"" << escaped(c.failure->message) << "\" type=\"regression\">"
          << escaped(c.failure->details) << "</failure>\n    </testcase>\n";
    }
    xml << "  </testsuite>\n";
  }
  xml << "</testsuites>\n";
  return xml.str();
}

void write_junit(const std::filesystem::path& file, const std::string& name, const std::vector<JunitSuite>& suites) {
  write_output_file(file, junit_xml(name, suites));
}

}  // namespace ominus::verify
