#include "gate/replay.hpp"

#include <algorithm>
#include <ostream>
#include <stdexcept>

#include "check.hpp"
#include "properties.hpp"

namespace ominus::verify {

std::vector<props::Subject> select_subjects(const std::vector<std::string>& only,
                                            const std::vector<std::string>& inject) {
  std::vector<props::Subject> subjects;
  for (const std::string& name : only)
    if (find_implementation(name) == nullptr)
      throw std::invalid_argument("--impl " + name + ": no such implementation");
  for (const props::Subject& s : props::registered_subjects())
    if (only.empty() || std::find(only.begin(), only.end(), s.name) != only.end()) subjects.push_back(s);
  for (const std::string& spec : inject) {
    const auto eq = spec.find('=');
    const props::Subject* mutant = eq == std::string::npos ? nullptr : props::find_mutant(spec.substr(eq + 1));
    if (mutant == nullptr) throw std::invalid_argument("--inject " + spec + ": expected implementation=mutant");
    bool found = false;
    for (props::Subject& s : subjects)
      if (s.name == spec.substr(0, eq)) {
        s = *mutant;
        s.name = spec.substr(0, eq);
        found = true;
      }
    if (!found) throw std::invalid_argument("--inject " + spec + ": no such implementation among those checked");
  }
  return subjects;
}

std::vector<props::Subject> select_sequence_subjects(const std::vector<std::string>& only) {
  std::vector<props::Subject> subjects;
  for (const Implementation* impl : registry()) {
    if (!only.empty() && std::find(only.begin(), only.end(), impl->name) == only.end()) continue;
    const std::vector<Sequence> declared = sequences_of(*impl);
    for (std::size_t k = 1; k < declared.size(); ++k) subjects.push_back(props::subject_of(*impl, declared[k]));
  }
  return subjects;
}

int replay(const ReplayOptions& options, std::ostream& out, std::ostream& errors) {
  std::vector<props::Subject> subjects;
  try {
    subjects = select_subjects({options.implementation}, options.inject);
    if (options.sequence && *options.sequence != subjects.front().sequence) {
      if (!options.inject.empty()) throw std::invalid_argument("--inject applies to an implementation's own sequence");
      subjects.front() = props::subject_of(*find_implementation(options.implementation), *options.sequence);
    }
  } catch (const std::exception& e) {
    errors << "ominus check: " << e.what() << "\n";
    return 2;
  }
  const auto properties = props::properties();
  const auto property = std::find_if(properties.begin(), properties.end(),
                                     [&](const props::Property& p) { return p.name == options.property; });
  if (property == properties.end()) {
    errors << "ominus check: no property named '" << options.property << "'\n";
    return 2;
  }
  if (const auto why = props::not_applicable(*property, subjects.front())) {
    errors << "ominus check: " << options.property << " does not apply to " << options.implementation << ": " << *why
           << "\n";
    return 2;
  }
  const props::CheckOutcome outcome = props::run_property(*property, subjects.front(), {.seed = options.seed});
  out << outcome.id << " with seed " << options.seed << ": " << (outcome.passed ? "holds" : "FAILS") << "\n"
      << outcome.message << "\n";
  return outcome.passed ? 0 : 1;
}

std::string replay_command(const std::string& program, const std::string& property, const std::string& implementation,
                           const std::vector<std::string>& inject, std::uint64_t seed,
                           std::optional<Sequence> sequence) {
  std::string command =
      program + " check --property " + property + " --impl " + implementation + " --seed " + std::to_string(seed);
  if (sequence) command += " --sequence " + name_of(*sequence);
  for (const std::string& spec : inject)
    if (spec.rfind(implementation + "=", 0) == 0) command += " --inject " + spec;
  return command;
}

}  // namespace ominus::verify
