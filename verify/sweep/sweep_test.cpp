// `ominus sweep`: the CSV it writes, the numbers in it, its options, its plots.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <tuple>

#include "io/csv.hpp"
#include "ominus/implementation.hpp"
#include "report/speed_plot.hpp"
#include "sweep/plot.hpp"
#include "sweep/sweep.hpp"

namespace ominus::verify {
namespace {

namespace fs = std::filesystem;

struct Table {
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;

  double number(std::size_t row, const std::string& column) const {
    double v = 0;
    std::string reason;
    EXPECT_TRUE(csv::parse_number(rows.at(row).at(column), v, reason)) << column << ": " << reason;
    return v;
  }
};

Table read_csv(const fs::path& path) {
  std::ifstream in(path);
  Table t;
  std::string line;
  if (!std::getline(in, line)) return t;
  for (std::string_view f : csv::split(line)) t.header.emplace_back(f);
  while (std::getline(in, line)) {
    const auto fields = csv::split(line);
    EXPECT_EQ(fields.size(), t.header.size()) << line;
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < fields.size() && i < t.header.size(); ++i) row[t.header[i]] = std::string(fields[i]);
    t.rows.push_back(std::move(row));
  }
  return t;
}

struct SweepRun {
  int status;
  std::string out, err;
};

fs::path fresh_directory(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("ominus-sweep-test-" + name + "-" + std::to_string(getpid()));
  fs::remove_all(d);
  return d;
}

SweepRun run(const SweepOptions& options) {
  std::ostringstream out, err;
  const int status = sweep(options, out, err);
  return {status, out.str(), err.str()};
}

SweepOptions small_in(const fs::path& directory) {
  SweepOptions o;
  o.implementations = {"analytic", "reference"};
  o.approaches = {"output_lock"};
  o.from = 1e-2;
  o.to = 1e-20;
  o.points_per_decade = 1;
  o.directory = directory;
  o.plots = false;
  return o;
}

// A sweep of analytic and reference from output_lock, 1e-2 .. 1e-20, one point a decade, no plots; its
// directory is removed after the test.
class Sweep : public ::testing::Test {
 protected:
  SweepOptions small(const std::string& name) {
    directories_.push_back(fresh_directory(name));
    return small_in(directories_.back());
  }
  void TearDown() override {
    for (const fs::path& d : directories_) fs::remove_all(d);
  }

 private:
  std::vector<fs::path> directories_;
};

TEST_F(Sweep, WritesOneRowPerPointAndImplementationUnderTheDocumentedHeader) {
  const SweepOptions o = small("rows");
  const SweepRun r = run(o);
  ASSERT_EQ(r.status, 0) << r.err;
  const Table t = read_csv(o.directory / "sweep.csv");
  std::vector<std::string> expected;
  for (const auto& [name, what] : sweep_columns()) expected.emplace_back(name);
  EXPECT_EQ(t.header, expected);
  for (const char* column : {"approach", "distance", "cos_pitch", "impl", "status", "jacobian_error", "condition",
                             "oracle_jacobian_norm", "jacobian_norm", "rotation_error_ulps"})
    EXPECT_NE(std::find(t.header.begin(), t.header.end(), column), t.header.end()) << column;
  // output_lock: 4 roll-yaw pairs at 2 poles; 19 grid points 1e-2 .. 1e-20; 2 implementations.
  EXPECT_EQ(t.rows.size(), 8u * 19 * 2);
  std::map<std::string, int> per_pole;
  for (const auto& row : t.rows) ++per_pole[row.at("pole")];
  EXPECT_EQ(per_pole["+1"], per_pole["-1"]);
  EXPECT_TRUE(fs::exists(o.directory / "sweep.md"));
  EXPECT_NE(r.out.find("304 rows"), std::string::npos) << r.out;
}

TEST_F(Sweep, DistancesAreTheOraclesAndFollowTheGrid) {
  const SweepOptions o = small("grid");
  ASSERT_EQ(run(o).status, 0);
  const Table t = read_csv(o.directory / "sweep.csv");
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const double target = t.number(i, "target"), distance = t.number(i, "distance"), c = t.number(i, "cos_pitch");
    // Rounding the angles to doubles moves the distance a little; far more only where doubles run out.
    if (target >= 1e-28) {
      EXPECT_NEAR(std::log10(distance), std::log10(target), 0.05) << i;
    }
    EXPECT_NEAR(distance, c * c / (1 + std::sqrt(1 - c * c)), 1e-5 * distance) << i;  // 1 - |a_x| from c'
  }
}

TEST_F(Sweep, AnalyticStaysAccurateWhileTheReferenceDegradesTowardLock) {
  const SweepOptions o = small("accuracy");
  ASSERT_EQ(run(o).status, 0);
  const Table t = read_csv(o.directory / "sweep.csv");
  double reference_far = 0, reference_near = 0;  // worst J error at 1 - |a_x| >= 1e-3, and in [1e-13, 1e-11]
  int reference_singular = 0, analytic_rows = 0;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const auto& row = t.rows[i];
    const double distance = t.number(i, "distance"), error = t.number(i, "jacobian_error");
    if (row.at("impl") == "analytic") {
      ++analytic_rows;
      EXPECT_EQ(row.at("status"), "ok") << i;
      EXPECT_LT(error, 32 * 0x1p-53) << "at 1 - |a_x| = " << distance;
      EXPECT_LT(t.number(i, "rotation_error_ulps"), 16) << "at 1 - |a_x| = " << distance;
      continue;
    }
    if (row.at("status") == "singular") {
      ++reference_singular;
      EXPECT_EQ(row.at("finite"), "0");
      EXPECT_EQ(row.at("jacobian_error"), "nan");  // written as such, not as a number
      EXPECT_LT(distance, 1e-15);                  // 1 - a_x^2 rounds to 0 only there
      continue;
    }
    if (distance >= 1e-3) reference_far = std::max(reference_far, error);
    if (distance >= 1e-13 && distance <= 1e-11) reference_near = std::max(reference_near, error);
  }
  EXPECT_EQ(analytic_rows, 8 * 19);
  EXPECT_LT(reference_far, 1e-12);  // ~ u / c'^2 = u / 2e-3
  EXPECT_GT(reference_near, 1e-7);  // ~ u / c'^2 = u / (2e-12)
  EXPECT_GT(reference_singular, 0);
}

// (+): t1 (+) t2 walked to its lock; only implementations with a (+) have
// rows there, each with t2; analytic's (+) stays within its claim while the
// closed form's loses u / c'.
TEST_F(Sweep, ComposeApproachesMeasureEachImplementationsOwnCompose) {
  SweepOptions o = small("compose");
  o.implementations = {"analytic", "reference", "kinematic"};
  o.approaches = {"compose_output_lock", "compose_pitch_sum"};
  const SweepRun r = run(o);
  ASSERT_EQ(r.status, 0) << r.err;
  const Table t = read_csv(o.directory / "sweep.csv");
  // 8 + 6 directions at 19 grid points; kinematic has no (+).
  EXPECT_EQ(t.rows.size(), 14u * 19 * 2);
  double reference_near = 0;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const auto& row = t.rows[i];
    EXPECT_NE(row.at("impl"), "kinematic");
    EXPECT_FALSE(row.at("theta2").empty()) << i;
    const double distance = t.number(i, "distance"), error = t.number(i, "jacobian_error");
    if (row.at("impl") == "analytic") {
      EXPECT_LT(error, 32 * 0x1p-53) << "at 1 - |a_x| = " << distance;
      EXPECT_LT(t.number(i, "rotation_error_ulps"), 16) << "at 1 - |a_x| = " << distance;
    } else if (distance >= 1e-13 && distance <= 1e-11 && row.at("status") == "ok") {
      reference_near = std::max(reference_near, error);
    }
  }
  EXPECT_GT(reference_near, 1e-11);  // the closed form's J, ~ u / c' (c' ~ 1.4e-6 there)
  std::ifstream md(o.directory / "sweep.md");
  const std::string summary((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(summary.find("no (+)"), std::string::npos);
}

TEST_F(Sweep, CountsNonFiniteResultsInTheSummary) {
  const SweepOptions o = small("count");
  const SweepRun r = run(o);
  ASSERT_EQ(r.status, 0);
  const Table t = read_csv(o.directory / "sweep.csv");
  int non_finite = 0;
  for (const auto& row : t.rows) non_finite += row.at("impl") == "reference" && row.at("finite") == "0";
  ASSERT_GT(non_finite, 0);
  EXPECT_NE(r.out.find("reference: "), std::string::npos);
  EXPECT_NE(r.out.find(", " + std::to_string(non_finite) + " non-finite"), std::string::npos) << r.out;
}

TEST_F(Sweep, RejectsAnUnknownImplementationNamingTheKnownOnes) {
  SweepOptions o = small("unknown");
  o.implementations = {"analytic", "no_such_thing"};
  const SweepRun r = run(o);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown implementation 'no_such_thing'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("analytic"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(o.directory / "sweep.csv"));
}

TEST_F(Sweep, RejectsAnUnknownApproachAndAnEmptyGrid) {
  SweepOptions o = small("bad");
  o.approaches = {"sideways"};
  SweepRun r = run(o);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown approach 'sideways'"), std::string::npos) << r.err;
  o = small("bad");
  o.to = 0;
  r = run(o);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--from"), std::string::npos) << r.err;
}

TEST_F(Sweep, ShowsProgressWhenAsked) {
  SweepOptions o = small("progress");
  o.progress = true;
  const SweepRun r = run(o);
  ASSERT_EQ(r.status, 0);
  EXPECT_NE(r.err.find("ominus sweep: done, 152 in"), std::string::npos) << r.err;
  o.progress = false;
  EXPECT_EQ(run(o).err, "");  // not a terminal: quiet
}

TEST_F(Sweep, WithoutGnuplotWritesTheCsvAndSaysThePlotsWereSkipped) {
  SweepOptions o = small("no-gnuplot");
  o.plots = true;
  o.gnuplot = "/nonexistent/gnuplot";
  const SweepRun r = run(o);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(o.directory / "sweep.csv"));
  EXPECT_NE(r.out.find("plot skipped: '/nonexistent/gnuplot' not found (install gnuplot-nox"), std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(o.directory / "sweep-jacobian.png"));
}

bool gnuplot_on_path() { return std::system("command -v gnuplot > /dev/null 2>&1") == 0; }

// A registered implementation's value without its J, as a peer without J(-)
// gives it: J filled with NaN, no (+).
PoseResult inverse_value_only(const Pose& t, Jacobian* J) {
  const PoseResult r = registry().front()->inverse(t, J);
  if (J != nullptr) J->setConstant(std::numeric_limits<double>::quiet_NaN());
  return r;
}
const Implementation* value_only() {
  static const Implementation implementation = [] {
    Implementation i = *registry().front();
    i.name = "valueonly";
    i.inverse = inverse_value_only;
    i.inverse_batch = nullptr;
    i.has_jacobian = false;
    i.compose = nullptr;
    i.compose_batch = nullptr;
    return i;
  }();
  return &implementation;
}

// Three PNGs; gnuplot has nothing to complain about (it would, of curves
// with no valid point: J of an implementation that gives none), and nothing
// but the plots and their scripts is left beside the results.
TEST_F(Sweep, DrawsThreePngPlotsWithGnuplot) {
  if (!gnuplot_on_path()) GTEST_SKIP() << "gnuplot is not installed (scripts/setup main installs gnuplot-nox)";
  SweepOptions o = small("plots");
  o.approaches = {"output_lock", "input_lock"};
  o.implementations.emplace_back("valueonly");  // no J: its curves of J would have no point
  o.also_known = {value_only()};
  o.plots = true;
  const SweepRun r = run(o);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* name : {"sweep-jacobian.png", "sweep-norm.png", "sweep-rotation.png"}) {
    const fs::path png = o.directory / name;
    ASSERT_TRUE(fs::exists(png)) << r.out;
    std::ifstream in(png, std::ios::binary);
    char magic[8] = {};
    in.read(magic, sizeof magic);
    EXPECT_EQ(std::string(magic + 1, 3), "PNG") << name;
    EXPECT_GT(fs::file_size(png), 10000u) << name;  // drawn, not an empty canvas
    EXPECT_TRUE(fs::exists(o.directory / (std::string(name) + ".gp"))) << name;
  }
  EXPECT_EQ(r.err.find("gnuplot on"), std::string::npos) << "gnuplot complained: " << r.err;
  for (const fs::directory_entry& e : fs::directory_iterator(o.directory))
    EXPECT_NE(e.path().extension(), ".log") << "a log beside the results: " << e.path();
  EXPECT_NE(r.out.find("plot: "), std::string::npos);
}

// How a series of a gnuplot script is drawn, as far as a reader tells series
// apart: colour, point type (none for lines) and dash type.
using SeriesLook = std::tuple<std::string, std::string, std::string>;

std::string word_after(const std::string& line, const std::string& key, const std::string& otherwise) {
  const auto at = line.find(key);
  if (at == std::string::npos) return otherwise;
  const auto start = at + key.size();
  return line.substr(start, line.find_first_of(" ,\\", start) - start);
}

// Each `plot` command's series (one a line: `... using X:Y with STYLE title ...`).
std::vector<std::vector<std::pair<std::string, SeriesLook>>> plot_series(const std::string& script) {
  std::vector<std::vector<std::pair<std::string, SeriesLook>>> plots;
  std::istringstream lines(script);
  for (std::string line; std::getline(lines, line);) {
    if (line.starts_with("plot ")) plots.emplace_back();
    if (plots.empty() || line.find(" using ") == std::string::npos) continue;
    const std::string style = line.substr(line.find(" with "));
    plots.back().push_back({word_after(line, " title ", "?"),
                            {word_after(style, " lc rgb ", "default"), word_after(style, " pt ", "none"),
                             word_after(style, " dt ", "1")}});
  }
  return plots;
}

// The two series of one plot, if any, that look alike.
std::string twins(const std::string& script) {
  for (const auto& plot : plot_series(script)) {
    std::map<SeriesLook, std::string> seen;
    for (const auto& [title, look] : plot) {
      const auto [it, fresh] = seen.emplace(look, title);
      if (!fresh) return it->second + " and " + title;
    }
  }
  return {};
}

std::string file_text(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(Plots, NoTwoSeriesOfAPlotShareColourPointTypeAndDash) {
  Figure f;
  f.data_file = "data.dat";
  f.panels.resize(2);
  for (std::size_t i = 0; i < 150; ++i)
    f.panels[i % 2].curves.push_back({std::to_string(i), 0, 1, 2, series_style(i, 1.5)});
  const std::string script = gnuplot_script(f, "plot.png");
  ASSERT_EQ(plot_series(script).size(), 2u);
  EXPECT_EQ(plot_series(script)[0].size(), 75u);
  EXPECT_EQ(twins(script), "");
}

// A sweep of every registered implementation and one that gives no J,
// plotted by a stand-in for gnuplot that draws nothing: the scripts are
// what is checked.
SweepOptions every_implementation_in(const fs::path& directory) {
  SweepOptions o = small_in(directory);
  o.implementations.clear();
  for (const Implementation* i : registry()) o.implementations.emplace_back(i->name);
  o.implementations.emplace_back("valueonly");
  o.also_known = {value_only()};
  o.approaches = {"output_lock", "input_lock"};
  o.to = 1e-4;
  o.plots = true;
  o.gnuplot = "/bin/true";
  return o;
}

// The plots of J (its error, its norm) leave out an implementation that
// gives none, which the rotation plot draws; with no J at all they are not
// drawn, and the summary says why.
TEST_F(Sweep, PlotsOfJLeaveOutImplementationsWithoutJ) {
  const SweepOptions o = every_implementation_in(small("no-j-curves").directory);
  const SweepRun r = run(o);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* name : {"sweep-jacobian.png.gp", "sweep-norm.png.gp", "sweep-rotation.png.gp"}) {
    const std::string script = file_text(o.directory / name);
    ASSERT_FALSE(script.empty()) << name;
    EXPECT_EQ(script.find("'valueonly'") != std::string::npos, std::string(name) == "sweep-rotation.png.gp") << name;
  }

  SweepOptions only = small("no-j-at-all");
  only.implementations = {"valueonly"};
  only.also_known = {value_only()};
  only.plots = true;
  only.gnuplot = "/bin/true";
  const SweepRun no_j = run(only);
  ASSERT_EQ(no_j.status, 0) << no_j.err;
  EXPECT_FALSE(fs::exists(only.directory / "sweep-jacobian.png.gp"));
  EXPECT_FALSE(fs::exists(only.directory / "sweep-norm.png.gp"));
  EXPECT_TRUE(fs::exists(only.directory / "sweep-rotation.png.gp"));
  EXPECT_NE(no_j.out.find("sweep-jacobian.png: no implementation here gives J"), std::string::npos) << no_j.out;
}

// ... and in each of the sweep's own plots, no two series look alike.
TEST_F(Sweep, NoTwoSeriesOfItsPlotsLookAlike) {
  const SweepOptions o = every_implementation_in(small("styles").directory);
  const SweepRun r = run(o);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* name : {"sweep-jacobian.png.gp", "sweep-norm.png.gp", "sweep-rotation.png.gp"}) {
    const std::string script = file_text(o.directory / name);
    ASSERT_FALSE(plot_series(script).empty()) << name;
    EXPECT_EQ(twins(script), "") << name;
  }
}

// Names in plots appear as written: the speed plot's tick labels are
// implementation names, which gnuplot's enhanced text would set with
// subscripts at every underscore (ceres_jet_value).
TEST(Plots, SpeedPlotTickLabelsAreNotEnhancedText) {
  const std::string script = speed_plot_script("speed.png", "speed.dat");
  std::istringstream lines(script);
  bool found = false;
  for (std::string line; std::getline(lines, line);)
    if (line.starts_with("set xtics")) {
      found = true;
      EXPECT_NE(line.find("noenhanced"), std::string::npos) << line;
    }
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace ominus::verify
