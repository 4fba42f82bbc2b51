// JUnit XML, the report format CI systems read (GitLab, Jenkins, GitHub
// actions' test reporters): one <testsuite> per kind of check, one <testcase>
// per check, a <failure> with the message and details where it failed, a
// <skipped> with the reason where it was not judged.  A CI system tracks a
// test by its name, so names stay the same from run to run; what changes
// (a fresh seed) goes in the suite's <properties> and the failure text.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ominus::verify {

struct JunitFailure {
  std::string message;  // one line
  std::string details;  // e.g. the shrunk counterexample and the replay line
};

struct JunitCase {
  std::string name;
  std::optional<JunitFailure> failure;
  std::optional<std::string> skipped;  // why it was not judged
  double seconds = 0;
};

struct JunitSuite {
  std::string name;
  std::vector<JunitCase> cases;
  std::vector<std::pair<std::string, std::string>> properties = {};  // (name, value), e.g. the seeds
};

// The document, with the characters XML forbids in text replaced.
std::string junit_xml(const std::string& name, const std::vector<JunitSuite>& suites);
// Writes it through the checked writer: throws OutputError naming the file.
void write_junit(const std::filesystem::path& file, const std::string& name, const std::vector<JunitSuite>& suites);

}  // namespace ominus::verify
