#include "io/progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <ostream>

namespace ominus::verify {
namespace {
std::string seconds_text(double seconds) {
  char buffer[32];
  if (seconds < 60)
    std::snprintf(buffer, sizeof buffer, "%.0f s", seconds);
  else
    std::snprintf(buffer, sizeof buffer, "%d min %02d s", static_cast<int>(seconds / 60),
                  static_cast<int>(seconds) % 60);
  return buffer;
}
}  // namespace

Progress::Progress(std::ostream& out, std::string what, std::size_t total, bool enabled)
    : out_(out),
      what_(std::move(what)),
      total_(total),
      enabled_(enabled && total > 0),
      in_place_(stderr_is_terminal()),
      shown_(in_place_ ? -1 : 0) {}  // a log gets its first line at 10 %

bool Progress::stderr_is_terminal() { return isatty(STDERR_FILENO) == 1; }

void Progress::advance(std::size_t steps) {
  done_ += steps;
  if (!enabled_) return;
  const int percent = static_cast<int>(100 * done_ / total_);
  const int shown = in_place_ ? percent : percent / 10;
  if (shown == shown_ || done_ >= total_) return;
  shown_ = shown;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double left = elapsed / static_cast<double>(done_) * static_cast<double>(total_ - done_);
  out_ << (in_place_ ? "\r" : "") << what_ << ": " << percent << " % (" << done_ << " of " << total_ << "), "
       << seconds_text(left) << " left" << (in_place_ ? "   " : "\n") << std::flush;
}

void Progress::finish() {
  if (!enabled_) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  out_ << (in_place_ ? "\r" : "") << what_ << ": done, " << total_ << " in " << seconds_text(elapsed)
       << "            \n"
       << std::flush;
}

}  // namespace ominus::verify
