// Progress of a long loop on a terminal: percent done and the time left,
// redrawn in place on a tty, one line per tenth otherwise.
#pragma once

#include <chrono>
#include <cstddef>
#include <iosfwd>
#include <string>

namespace ominus::verify {

class Progress {
 public:
  // Silent unless `enabled`.
  Progress(std::ostream& out, std::string what, std::size_t total, bool enabled);
  void advance(std::size_t steps = 1);
  void finish();  // the final line (when enabled)

  // True when stderr is a terminal: the default for showing progress.
  static bool stderr_is_terminal();

 private:
  std::ostream& out_;
  std::string what_;
  std::size_t total_, done_ = 0;
  bool enabled_, in_place_;
  int shown_;  // the last percent (tty) or tenth (otherwise) drawn
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace ominus::verify
