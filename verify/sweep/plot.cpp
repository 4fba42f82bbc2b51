#include "sweep/plot.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <iterator>
#include <numeric>
#include <sstream>

#include "io/output_file.hpp"

namespace ominus::verify {
namespace {

// gnuplot strings are single-quoted; a quote inside is doubled.
std::string gnuplot_string(const std::string& text) {
  std::string q = "'";
  for (char c : text) {
    q += c;
    if (c == '\'') q += '\'';
  }
  return q + "'";
}

// A label in gnuplot's enhanced text mode: markup such as 10^{-3} or {/Symbol q} is kept, underscores are literal.
std::string text(const std::string& label) {
  std::string escaped;
  for (char c : label) {
    if (c == '_') escaped += '\\';
    escaped += c;
  }
  return gnuplot_string(escaped);
}

// c' = cos(theta) at distance x = 1 - |sin(theta)|, and back: x = c'^2 / (1 + sqrt(1 - c'^2)) without cancellation.
double distance_at_cos(double c) { return c * c / (1 + std::sqrt(1 - c * c)); }

// The program as execvp would find it, or empty.
std::string find_program(const std::string& program) {
  if (program.find('/') != std::string::npos) return access(program.c_str(), X_OK) == 0 ? program : std::string();
  const char* path = std::getenv("PATH");
  std::istringstream directories(path != nullptr ? path : "/usr/bin:/bin");
  for (std::string directory; std::getline(directories, directory, ':');) {
    const std::string candidate = (directory.empty() ? std::string(".") : directory) + "/" + program;
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return {};
}

// Runs `program script` in `directory`; the exit status (-1 if it could not
// start) and what it printed, captured in an unlinked temporary file so
// that nothing is left beside the plots.
struct Ran {
  int status = -1;
  std::string output;
};
Ran run_in(const std::filesystem::path& directory, const std::string& program, const std::string& script) {
  std::string name = (std::filesystem::temp_directory_path() / "ominus-gnuplot-XXXXXX").string();
  const int log = mkstemp(name.data());
  if (log >= 0) unlink(name.c_str());
  Ran ran;
  const pid_t pid = fork();
  if (pid < 0) {
    if (log >= 0) close(log);
    return ran;
  }
  if (pid == 0) {
    // Only async-signal-safe calls between fork and exec.
    if (chdir(directory.c_str()) != 0) _exit(126);
    if (log >= 0) {
      dup2(log, STDOUT_FILENO);
      dup2(log, STDERR_FILENO);
      close(log);
    }
    char* const argv[] = {const_cast<char*>(program.c_str()), const_cast<char*>(script.c_str()), nullptr};
    execv(program.c_str(), argv);
    _exit(127);
  }
  int status = 0;
  if (waitpid(pid, &status, 0) == pid && WIFEXITED(status)) ran.status = WEXITSTATUS(status);
  if (log >= 0) {
    lseek(log, 0, SEEK_SET);
    std::array<char, 4096> buffer{};
    for (ssize_t n; (n = read(log, buffer.data(), buffer.size())) > 0;)
      ran.output.append(buffer.data(), static_cast<std::size_t>(n));
    close(log);
  }
  return ran;
}

// Colours apart for the colour-blind (ColorBrewer's Dark2 and a few more).
constexpr const char* kSeriesColours[] = {"#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e", "#e6ab02", "#a6761d"};
// Open and filled squares, circles, triangles... (gnuplot's pngcairo numbering): one fewer than the colours.
constexpr int kSeriesPoints[] = {4, 6, 8, 10, 12, 14};

}  // namespace

std::string series_style(std::size_t i, double line_width) {
  constexpr std::size_t colours = std::size(kSeriesColours), points = std::size(kSeriesPoints);
  static_assert(std::gcd(colours, points) == 1, "colour and point type repeat together only after their product");
  std::ostringstream style;
  style << "linespoints lw " << line_width << " pt " << kSeriesPoints[i % points] << " ps 0.6 lc rgb '"
        << kSeriesColours[i % colours] << "' dt " << 1 + i / (colours * points);
  return style.str();
}

std::string gnuplot_script(const Figure& figure, const std::filesystem::path& png) {
  const int columns = std::max(1, figure.columns);
  const int rows = (static_cast<int>(figure.panels.size()) + columns - 1) / columns;
  std::ostringstream s;
  s << "# Draws " << png.filename().string() << " from " << figure.data_file.string() << "; run `gnuplot "
    << png.filename().string() << ".gp` in this directory.\n"
    << "set terminal pngcairo size " << 640 * columns << "," << 80 + 540 * rows
    << " font 'DejaVu Sans,10' linewidth 1.2\n"
    << "set output " << gnuplot_string(png.filename().string()) << "\n"
    << "set datafile missing 'nan'\n"
    << "set logscale xy\n"
    << "set format x '10^{%L}'\nset format y '10^{%L}'\n"
    << "set xlabel " << text(figure.x_label) << "\n"
    << "set ylabel " << text(figure.y_label) << "\n"
    << "set grid xtics ytics mxtics mytics lc rgb '#dddddd'\n"
    << "set key outside below center horizontal maxcols 4 font ',9'\n";
  if (figure.x_left != figure.x_right) s << "set xrange [" << figure.x_left << ":" << figure.x_right << "]\n";
  if (figure.y_min > 0) s << "set yrange [" << figure.y_min << ":*]\n";
  if (figure.cos_pitch_top_axis && figure.x_left != figure.x_right) {
    // The top axis is the bottom one, ticked where c' is a power of ten (gnuplot cannot link a log axis).
    s << "set logscale x2\nset x2range [" << figure.x_left << ":" << figure.x_right << "]\n"
      << "set x2label 'cos {/Symbol q}  (c'' for the output)'\nset xtics nomirror\nset x2tics font ',8' (";
    const double lo = std::min(figure.x_left, figure.x_right), hi = std::max(figure.x_left, figure.x_right);
    bool first = true;
    for (int k = 0; k < 340; ++k) {
      const double x = distance_at_cos(std::pow(10.0, -k));
      if (x < lo || x > hi) continue;
      s << (first ? "" : ", ") << "'10^{" << -k << "}' " << x;
      first = false;
    }
    s << ")\n";
  }
  s << "set multiplot layout " << rows << "," << columns << " title " << text(figure.title) << " font ',13'\n";
  for (const Panel& panel : figure.panels) {
    s << "set title " << text(panel.title) << "\n";
    if (panel.curves.empty()) {
      s << "plot 1/0 notitle\n";
      continue;
    }
    s << "plot ";
    for (std::size_t i = 0; i < panel.curves.size(); ++i) {
      const Curve& c = panel.curves[i];
      s << (i == 0 ? "" : ", \\\n     ") << gnuplot_string(figure.data_file.string()) << " index " << c.data_index
        << " using " << c.x_column << ":" << c.y_column << " with " << c.style << " title " << text(c.title);
    }
    s << "\n";
  }
  s << "unset multiplot\n";
  return s.str();
}

PlotOutcome draw(const Figure& figure, const std::filesystem::path& png, const std::string& gnuplot_program) {
  return draw_script(gnuplot_script(figure, png), png, gnuplot_program);
}

PlotOutcome draw_script(const std::string& script_text, const std::filesystem::path& png,
                        const std::string& gnuplot_program) {
  const std::string program = find_program(gnuplot_program);
  if (program.empty()) return {false, "'" + gnuplot_program + "' not found (install gnuplot-nox for the plots)"};
  const std::filesystem::path directory = png.has_parent_path() ? png.parent_path() : std::filesystem::path(".");
  const std::string script_name = png.filename().string() + ".gp";
  write_output_file(directory / script_name, script_text);
  const Ran ran = run_in(directory, program, script_name);
  if (ran.status != 0)
    return {false, program + " " + script_name + " failed (exit " + std::to_string(ran.status) + ")", ran.output};
  return {true, {}, ran.output};
}

}  // namespace ominus::verify
