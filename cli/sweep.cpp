#include "sweep.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <iostream>
#include <numbers>
#include <ostream>
#include <sstream>
#include <thread>

#include "csv.hpp"
#include "error_model.hpp"
#include "generators.hpp"
#include "ominus/euler.hpp"
#include "ominus/implementation.hpp"
#include "ominus/oracle.hpp"
#include "plot.hpp"
#include "progress.hpp"
#include "report_format.hpp"

namespace ominus::cli {
namespace {

constexpr double half_pi = std::numbers::pi / 2;  // fl(pi/2): 6.1e-17 below pi/2
constexpr double pi = std::numbers::pi;

// Every pose of the sweep has this translation: ordinary, all components non-zero.
const Translation kTranslation(0.9, -1.7, 2.3);

Pose make_pose(double roll, double pitch, double yaw) {
  Pose t;
  t << kTranslation, roll, pitch, yaw;
  return t;
}

// The angle delta off pi/2 at which 1 - |sin(pi/2 - delta)| = 1 - cos(delta) is d.
double angle_for_distance(double d) { return 2 * std::asin(std::sqrt(d / 2)); }

// One direction of approach: the pose at angle offset delta from the lock.
struct Direction {
  std::string label;  // no commas: it is a CSV field
  std::function<Pose(double delta)> pose_at;
};

struct Approach {
  ApproachInfo info;
  bool input_lock;  // the distance is the input's own (its pitch), not the output's
  std::vector<Direction> directions;
};

std::string angle_text(double a) {
  std::ostringstream s;
  s << a;
  return s.str();
}

std::vector<Approach> make_approaches() {
  std::vector<Approach> approaches;

  // The output at theta' = s (pi/2 - delta), its roll and yaw fixed; the input is the angles of R'^T.
  Approach output{{"output_lock",
                   "the output's pitch theta' -> +-pi/2 with its roll and yaw fixed (4 pairs), input = angles of R'^T"},
                  false,
                  {}};
  const std::pair<double, double> output_roll_yaw[] = {{0.3, -1.1}, {2.5, 0.9}, {-1.7, -2.8}, {0.0, 0.0}};
  for (double s : {1.0, -1.0})
    for (const auto& [roll, yaw] : output_roll_yaw)
      output.directions.push_back(
          {"psi'=" + angle_text(roll) + " phi'=" + angle_text(yaw), [s, roll, yaw](double delta) {
             const EulerAngles<double> in =
                 euler_from_rotation(transpose(rotation_from_euler(roll, s * (half_pi - delta), yaw)));
             return make_pose(in.roll, in.pitch, in.yaw);
           }});
  approaches.push_back(std::move(output));

  // Input theta = s pi/2 and phi = s psi put the output at lock (generators.hpp); leave by yaw, pitch or both.
  Approach pitch_family{
      {"pitch_family",
       "inputs theta = +-pi/2, phi = +-psi (psi = 0.8) pushed off by delta in yaw, in pitch (input at lock too), "
       "or both"},
      false,
      {}};
  constexpr double roll = 0.8;
  for (double s : {1.0, -1.0}) {
    pitch_family.directions.push_back(
        {"yaw", [s](double delta) { return make_pose(roll, s * half_pi, s * roll + delta); }});
    pitch_family.directions.push_back(
        {"pitch", [s](double delta) { return make_pose(roll, s * (half_pi - delta), s * roll); }});
    pitch_family.directions.push_back({"pitch+yaw", [s](double delta) {
                                         const double d = delta / std::numbers::sqrt2;
                                         return make_pose(roll, s * (half_pi - d), s * roll + d);
                                       }});
  }
  approaches.push_back(std::move(pitch_family));

  // Input psi = s1 pi/2, phi = pi/2 (a_x = s1): leave by roll, yaw or both; theta fixed per direction.
  Approach roll_yaw{
      {"roll_yaw_family", "inputs psi = +-pi/2, phi = pi/2 (any theta) pushed off by delta in roll, in yaw, or both"},
      false,
      {}};
  for (double s : {1.0, -1.0}) {
    roll_yaw.directions.push_back(
        {"roll theta=0.6", [s](double delta) { return make_pose(s * half_pi + delta, 0.6, half_pi); }});
    roll_yaw.directions.push_back(
        {"yaw theta=-1.1", [s](double delta) { return make_pose(s * half_pi, -1.1, half_pi - delta); }});
    roll_yaw.directions.push_back({"roll+yaw theta=0.3", [s](double delta) {
                                     const double d = delta / std::numbers::sqrt2;
                                     return make_pose(s * half_pi - d, 0.3, half_pi + d);
                                   }});
  }
  approaches.push_back(std::move(roll_yaw));

  // The input's own lock, theta -> s pi/2, with roll and yaw that keep the output away from lock.
  Approach input{
      {"input_lock", "the input's pitch theta -> +-pi/2 (roll, yaw fixed: 3 pairs); the output stays away from lock"},
      true,
      {}};
  const std::pair<double, double> input_roll_yaw[] = {{0.4, -1.3}, {2.2, 2.9}, {-0.6, 0.2}};
  for (double s : {1.0, -1.0})
    for (const auto& [r, y] : input_roll_yaw)
      input.directions.push_back({"psi=" + angle_text(r) + " phi=" + angle_text(y),
                                  [s, r, y](double delta) { return make_pose(r, s * (half_pi - delta), y); }});
  approaches.push_back(std::move(input));
  return approaches;
}

const std::vector<Approach>& all_approaches() {
  static const std::vector<Approach> approaches = make_approaches();
  return approaches;
}

// One point of the sweep.
struct SweepPoint {
  const Approach* approach;
  const Direction* direction;
  int step;
  double target;
  Pose pose;
};

// What the oracle says about a point.
struct Truth {
  oracle::Inverse inverse;
  double distance;  // of the lock approached
  int pole;         // sign of the pitch that approaches +-pi/2
  double condition;
  double jacobian_norm;
};

// One implementation at one point.
struct Measured {
  Status status;
  double cos_pitch;
  bool finite;
  double jacobian_error, jacobian_frobenius_error, jacobian_norm, rotation_ulps, translation_ulps;
};

Truth truth_at(const SweepPoint& point) {
  Truth t;
  t.inverse = oracle::inverse(point.pose);
  if (point.approach->input_lock) {
    using std::abs;
    const double cos_input = static_cast<double>(abs(cos(oracle::Real(point.pose[kPitch]))));
    t.distance = props::lock_distance(cos_input);
    t.pole = point.pose[kPitch] > 0 ? 1 : -1;
  } else {
    t.distance = props::lock_distance(t.inverse.cos_pitch);
    t.pole = t.inverse.pose[kPitch] > 0 ? 1 : -1;
  }
  t.condition = props::jacobian_condition(point.pose, t.inverse.cos_pitch);
  t.jacobian_norm = t.inverse.J_inv_t.norm();
  return t;
}

Measured measure(const Implementation& impl, const SweepPoint& point, const Truth& truth) {
  Jacobian J;
  const PoseResult r = impl.inverse(point.pose, &J);
  Measured m;
  m.status = r.status;
  m.cos_pitch = r.cos_pitch;
  m.finite = r.pose.allFinite() && J.allFinite();
  const double u = props::kUnitRoundoff;
  const double translation_norm = point.pose.head<3>().norm();
  m.jacobian_error = props::relative_jacobian_error(J, truth.inverse.J_inv_t, translation_norm);
  m.jacobian_frobenius_error = props::relative_frobenius_error(J, truth.inverse.J_inv_t);
  m.jacobian_norm = J.norm();
  m.rotation_ulps = props::rotation_error(r.pose, truth.inverse.pose) / u;
  m.translation_ulps = props::translation_error(r.pose, truth.inverse.pose, translation_norm) / u;
  return m;
}

std::vector<double> grid(double from, double to, int points_per_decade) {
  const double hi = std::max(from, to), lo = std::min(from, to);
  const int steps = static_cast<int>(std::lround(std::log10(hi / lo) * points_per_decade));
  std::vector<double> values;
  for (int k = 0; k <= steps; ++k) values.push_back(hi * std::pow(10.0, -static_cast<double>(k) / points_per_decade));
  return values;
}

// 6 significant digits: enough for an error, a norm or a distance; "nan", "inf" and "-inf" as such.
void append_short(std::string& out, double v) {
  if (std::isnan(v)) {
    out += "nan";
    return;
  }
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, 6);
  out.append(buffer, result.ptr);
}

void append_exact(std::string& out, double v) {
  if (std::isnan(v))
    out += "nan";
  else
    csv::append_number(out, v);
}

// Per implementation and approach: the counts and the worst finite errors.
struct Tally {
  int rows = 0, singular = 0, non_finite = 0, non_finite_singular = 0, non_finite_pose = 0;
  double max_jacobian_error = 0, at_distance = 0, max_rotation_ulps = 0;
  void add(const Measured& m, double distance) {
    ++rows;
    if (m.status == Status::singular) ++singular;
    if (std::isfinite(m.rotation_ulps))
      max_rotation_ulps = std::max(max_rotation_ulps, m.rotation_ulps);
    else
      ++non_finite_pose;
    if (!m.finite) {
      ++non_finite;
      if (m.status == Status::singular) ++non_finite_singular;
      return;
    }
    if (m.jacobian_error > max_jacobian_error) {
      max_jacobian_error = m.jacobian_error;
      at_distance = distance;
    }
  }
};

std::string join(const std::vector<std::string>& names, const char* separator) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : separator) + n;
  return s;
}

const char* const kPalette[] = {"#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e", "#e6ab02", "#a6761d"};

// The value a log axis can show: exact zeros at the floor (the bottom of the axis).
double at_least(double v, double floor) { return std::isnan(v) || v >= floor ? v : floor; }

}  // namespace

const std::vector<ApproachInfo>& sweep_approaches() {
  static const std::vector<ApproachInfo> infos = [] {
    std::vector<ApproachInfo> v;
    for (const Approach& a : all_approaches()) v.push_back(a.info);
    return v;
  }();
  return infos;
}

const std::vector<std::pair<std::string_view, std::string_view>>& sweep_columns() {
  static const std::vector<std::pair<std::string_view, std::string_view>> columns = {
      {"approach", "family of approach (output_lock, pitch_family, roll_yaw_family, input_lock)"},
      {"direction", "direction of approach within the family"},
      {"pole", "+1 or -1: the sign of the pitch that tends to +-pi/2 (the output's; the input's for input_lock)"},
      {"step", "index on the grid, 0 at --from"},
      {"target", "the grid value of 1 - |a_x| aimed at"},
      {"distance",
       "exact 1 - |a_x| of the lock approached, from the oracle (the input's 1 - |sin theta| for "
       "input_lock)"},
      {"cos_pitch", "exact c' = cos(theta') of the output, from the oracle"},
      {"x", "x, y, z, psi, theta, phi: the input pose, 17 significant digits (it round-trips into `ominus eval`)"},
      {"y", ""},
      {"z", ""},
      {"psi", ""},
      {"theta", ""},
      {"phi", ""},
      {"impl", "implementation"},
      {"status", "ok, singular or invalid_input, as the implementation says"},
      {"finite", "1 when the returned pose and Jacobian are all finite, else 0"},
      {"jacobian_error",
       "relative J error by output block vs the oracle (props/error_model.hpp); nan when J has a NaN"},
      {"jacobian_frobenius_error", "|J - J_oracle|_F / |J_oracle|_F"},
      {"condition", "kappa = (1 + |psi| + |theta| + |phi|) / c', the condition number of J"},
      {"jacobian_error_kappa_u", "jacobian_error / (kappa u), u = 2^-53"},
      {"oracle_jacobian_norm", "|J_oracle|_F"},
      {"jacobian_norm", "|J|_F of the implementation"},
      {"rotation_error_ulps", "geodesic angle between the returned and the exact rotation, in u"},
      {"translation_error_ulps", "|p' - p'_oracle| / (u |p|)"},
      {"impl_cos_pitch", "c' as the implementation reports it"},
  };
  return columns;
}

int sweep(const SweepOptions& options, std::ostream& out, std::ostream& errors) {
  const auto started = std::chrono::steady_clock::now();
  // Options.
  std::vector<const Implementation*> impls;
  if (options.implementations.empty()) {
    for (const Implementation* i : registry()) impls.push_back(i);
  }
  for (const std::string& name : options.implementations) {
    const Implementation* impl = find_implementation(name);
    if (impl == nullptr) {
      std::vector<std::string> known;
      for (const Implementation* i : registry()) known.emplace_back(i->name);
      errors << "ominus sweep: unknown implementation '" << name << "' (registered: " << join(known, ", ") << ")\n";
      return 2;
    }
    if (std::find(impls.begin(), impls.end(), impl) == impls.end()) impls.push_back(impl);
  }
  std::vector<const Approach*> approaches;
  for (const Approach& a : all_approaches())
    if (options.approaches.empty() ||
        std::find(options.approaches.begin(), options.approaches.end(), a.info.name) != options.approaches.end())
      approaches.push_back(&a);
  for (const std::string& name : options.approaches) {
    if (std::none_of(all_approaches().begin(), all_approaches().end(),
                     [&](const Approach& a) { return a.info.name == name; })) {
      std::vector<std::string> known;
      for (const Approach& a : all_approaches()) known.emplace_back(a.info.name);
      errors << "ominus sweep: unknown approach '" << name << "' (known: " << join(known, ", ") << ")\n";
      return 2;
    }
  }
  auto in_grid_range = [](double d) { return std::isfinite(d) && d > 0 && d < 1; };
  if (!in_grid_range(options.from) || !in_grid_range(options.to) || options.points_per_decade < 1) {
    errors << "ominus sweep: the grid needs 0 < --from, --to < 1 (distances 1 - |a_x|) and --points-per-decade >= 1\n";
    return 2;
  }

  // The points, then the oracle and every implementation at each (in parallel: the oracle dominates).
  const std::vector<double> targets = grid(options.from, options.to, options.points_per_decade);
  std::vector<SweepPoint> points;
  for (const Approach* a : approaches)
    for (const Direction& d : a->directions)
      for (std::size_t k = 0; k < targets.size(); ++k)
        points.push_back({a, &d, static_cast<int>(k), targets[k], d.pose_at(angle_for_distance(targets[k]))});
  std::vector<Truth> truths(points.size());
  std::vector<std::vector<Measured>> measured(points.size());
  {
    std::atomic<std::size_t> next{0}, done{0};
    auto work = [&] {
      for (std::size_t i; (i = next.fetch_add(1)) < points.size();) {
        truths[i] = truth_at(points[i]);
        for (const Implementation* impl : impls) measured[i].push_back(measure(*impl, points[i], truths[i]));
        done.fetch_add(1);
      }
    };
    const unsigned threads = options.threads > 0 ? options.threads : std::max(1u, std::thread::hardware_concurrency());
    std::vector<std::jthread> workers;
    for (unsigned t = 0; t < threads; ++t) workers.emplace_back(work);
    Progress progress(errors, "ominus sweep", points.size(), options.progress || Progress::stderr_is_terminal());
    for (std::size_t shown = 0; shown < points.size();) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      const std::size_t now = done.load();
      progress.advance(now - shown);
      shown = now;
    }
    progress.finish();
  }

  // sweep.csv
  std::error_code error;
  std::filesystem::create_directories(options.directory, error);
  const std::filesystem::path csv_path = options.directory / "sweep.csv";
  std::vector<std::vector<Tally>> tallies(approaches.size(), std::vector<Tally>(impls.size()));
  {
    std::ofstream csv_file(csv_path);
    if (!csv_file) {
      errors << "ominus sweep: cannot write " << csv_path.string() << "\n";
      return 1;
    }
    std::string line;
    for (const auto& [name, what] : sweep_columns()) line += (line.empty() ? "" : ",") + std::string(name);
    csv_file << line << '\n';
    for (std::size_t i = 0; i < points.size(); ++i) {
      const SweepPoint& p = points[i];
      const Truth& t = truths[i];
      const std::size_t a =
          static_cast<std::size_t>(std::find(approaches.begin(), approaches.end(), p.approach) - approaches.begin());
      std::string prefix = std::string(p.approach->info.name) + "," + p.direction->label + "," +
                           (t.pole > 0 ? "+1" : "-1") + "," + std::to_string(p.step) + ",";
      for (double v : {p.target, t.distance, t.inverse.cos_pitch}) {
        append_short(prefix, v);
        prefix += ',';
      }
      prefix.pop_back();
      for (int c = 0; c < 6; ++c) {
        prefix += ',';
        append_exact(prefix, p.pose[c]);
      }
      for (std::size_t j = 0; j < impls.size(); ++j) {
        const Measured& m = measured[i][j];
        tallies[a][j].add(m, t.distance);
        line = prefix;
        line += ',';
        line += impls[j]->name;
        line += ',';
        line += to_string(m.status);
        line += m.finite ? ",1," : ",0,";
        for (double v : {m.jacobian_error, m.jacobian_frobenius_error, t.condition,
                         m.jacobian_error / (t.condition * props::kUnitRoundoff), t.jacobian_norm, m.jacobian_norm,
                         m.rotation_ulps, m.translation_ulps}) {
          append_short(line, v);
          line += ',';
        }
        append_short(line, m.cos_pitch);
        csv_file << line << '\n';
      }
    }
    if (!csv_file) {
      errors << "ominus sweep: cannot write " << csv_path.string() << "\n";
      return 1;
    }
  }

  // The plots' data: per approach and implementation, per grid step the worst over the approach's directions.
  constexpr double kErrorFloor = 1e-18, kUlpsFloor = 0.1;
  const std::filesystem::path plot_data = options.directory / "sweep-plot.dat";
  {
    std::ofstream dat(plot_data);
    dat << "# Written by `ominus sweep` from sweep.csv. One block per approach and implementation (index = "
           "approach * "
        << impls.size()
        << " + implementation); per grid step the worst over the approach's directions and poles.\n"
           "# Exact zeros are written as the plots' floor ("
        << kErrorFloor << " relative, " << kUlpsFloor
        << " u); non-finite results are left out (nan when a step has none finite; the rotation needs only a finite "
           "pose).\n"
           "# step  distance_J  jacobian_error  distance_rotation  rotation_error_ulps  distance_first  "
           "jacobian_norm_first  oracle_norm_first  kappa_u_first\n";
    for (std::size_t a = 0; a < approaches.size(); ++a) {
      for (std::size_t j = 0; j < impls.size(); ++j) {
        dat << "# " << approaches[a]->info.name << " " << impls[j]->name << "\n";
        for (std::size_t k = 0; k < targets.size(); ++k) {
          double x_J = std::nan(""), worst_J = std::nan(""), x_rotation = std::nan(""), worst_rotation = std::nan("");
          double x_first = std::nan(""), norm_first = std::nan(""), oracle_first = std::nan(""),
                 kappa_u_first = std::nan("");
          for (std::size_t i = 0; i < points.size(); ++i) {
            if (points[i].approach != approaches[a] || points[i].step != static_cast<int>(k)) continue;
            const Measured& m = measured[i][j];
            const double d = truths[i].distance;
            if (std::isnan(x_first)) {  // the approach's first direction
              x_first = d;
              norm_first = m.finite ? m.jacobian_norm : std::nan("");
              oracle_first = truths[i].jacobian_norm;
              kappa_u_first = truths[i].condition * props::kUnitRoundoff;
            }
            if (m.finite && (std::isnan(worst_J) || m.jacobian_error > worst_J)) {
              worst_J = m.jacobian_error;
              x_J = d;
            }
            if (std::isfinite(m.rotation_ulps) && (std::isnan(worst_rotation) || m.rotation_ulps > worst_rotation)) {
              worst_rotation = m.rotation_ulps;
              x_rotation = d;
            }
          }
          std::string row = std::to_string(k);
          for (double v : {x_J, at_least(worst_J, kErrorFloor), x_rotation, at_least(worst_rotation, kUlpsFloor),
                           x_first, norm_first, oracle_first, kappa_u_first}) {
            row += ' ';
            append_short(row, v);
          }
          dat << row << '\n';
        }
        dat << "\n\n";
      }
    }
  }

  // The plots.
  std::vector<std::string> plot_files, plot_messages;
  if (options.plots) {
    const double x_left = std::min(1.0, targets.front() * 3), x_right = targets.back() / 30;
    auto figure = [&](const std::string& title, const std::string& y_label, double y_min, auto curves_of) {
      Figure f;
      f.title = title;
      f.x_label = "distance to the lock approached, 1 - |sin {/Symbol q}|  (lock to the right)";
      f.y_label = y_label;
      f.data_file = plot_data.filename();
      f.x_left = x_left;
      f.x_right = x_right;
      f.y_min = y_min;
      f.cos_pitch_top_axis = true;
      f.columns = approaches.size() == 1 ? 1 : 2;
      for (std::size_t a = 0; a < approaches.size(); ++a) {
        Panel panel;
        panel.title = std::string(approaches[a]->info.name) + ": " + std::to_string(approaches[a]->directions.size()) +
                      " directions" + (approaches[a]->input_lock ? " ({/Symbol q} = input pitch)" : "");
        curves_of(a, panel.curves);
        f.panels.push_back(std::move(panel));
      }
      return f;
    };
    // Implementations that share a value function give identical curves: the earlier ones are drawn wider,
    // so that each stays visible under the next.
    auto style = [&](std::size_t j) {
      return "linespoints lw " + fixed(1 + 0.35 * static_cast<double>(impls.size() - 1 - j), 1) + " pt " +
             std::to_string(4 + 2 * static_cast<int>(j % 6)) + " ps 0.6 lc rgb '" + kPalette[j % std::size(kPalette)] +
             "'";
    };
    auto impl_title = [&](std::size_t a, std::size_t j, bool pose_only = false) {
      const int non_finite = pose_only ? tallies[a][j].non_finite_pose : tallies[a][j].non_finite;
      std::string title(impls[j]->name);
      if (non_finite > 0) title += " (" + std::to_string(non_finite) + " non-finite)";
      return title;
    };
    auto index = [&](std::size_t a, std::size_t j) { return static_cast<int>(a * impls.size() + j); };
    const Figure jacobian = figure(
        "Jacobian error vs distance to gimbal lock (worst over directions and poles; non-finite results not drawn)",
        "relative error of J, worst output block  (0 drawn at 10^{-18})", kErrorFloor,
        [&](std::size_t a, std::vector<Curve>& curves) {
          for (std::size_t j = 0; j < impls.size(); ++j)
            curves.push_back({impl_title(a, j), index(a, j), 2, 3, style(j)});
          curves.push_back(
              {"{/Symbol k} u (first direction)", index(a, 0), 6, 9, "lines dt 2 lw 1.5 lc rgb '#444444'"});
        });
    const Figure rotation = figure(
        "Rotation error of the returned pose vs distance to gimbal lock (worst over "
        "directions and poles; non-finite poses not drawn)",
        "geodesic angle to the exact rotation, units of u = 2^{-53}  (0 drawn at 0.1)", kUlpsFloor,
        [&](std::size_t a, std::vector<Curve>& curves) {
          for (std::size_t j = 0; j < impls.size(); ++j)
            curves.push_back({impl_title(a, j, true), index(a, j), 4, 5, style(j)});
        });
    const Figure norm =
        figure("Frobenius norm of J vs distance to gimbal lock (first direction of each approach)",
               "Frobenius norm of the Jacobian (no units)", 0, [&](std::size_t a, std::vector<Curve>& curves) {
                 curves.push_back({"oracle", index(a, 0), 6, 8, "lines lw 5 lc rgb '#bbbbbb'"});
                 for (std::size_t j = 0; j < impls.size(); ++j)
                   curves.push_back({impl_title(a, j), index(a, j), 6, 7, style(j)});
               });
    for (const auto& [f, name] : {std::pair{&jacobian, "sweep-jacobian.png"}, std::pair{&norm, "sweep-norm.png"},
                                  std::pair{&rotation, "sweep-rotation.png"}}) {
      const PlotOutcome outcome = draw(*f, options.directory / name, options.gnuplot);
      if (outcome.drawn)
        plot_files.emplace_back(name);
      else
        plot_messages.push_back(outcome.message);
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  // The summary: stdout and sweep.md.
  std::vector<std::string> impl_names, approach_names;
  for (const Implementation* i : impls) impl_names.emplace_back(i->name);
  for (const Approach* a : approaches) approach_names.emplace_back(a->info.name);
  std::ostringstream command;
  command << "ominus sweep --impl " << join(impl_names, ",") << " --approach " << join(approach_names, ",")
          << " --from " << sci(std::max(options.from, options.to), 0) << " --to "
          << sci(std::min(options.from, options.to), 0) << " --points-per-decade " << options.points_per_decade;
  const std::size_t rows = points.size() * impls.size();

  std::ostringstream md;
  md << "# Sweep toward gimbal lock\n\n"
     << "Generated " << now_utc() << " by `" << command.str() << "` on " << machine_description() << ", in "
     << fixed(seconds, 1) << " s.\n\n"
     << "Each family of approach walks a log grid of the distance to the lock, 1 - |a_x| = 1 - |sin theta| of the "
        "pitch that tends to +-pi/2, from "
     << sci(targets.front(), 0) << " to " << sci(targets.back(), 0) << " (" << targets.size() << " steps, "
     << options.points_per_decade << " a decade), in several directions and at both poles: " << points.size()
     << " poses, each compared with the oracle, " << rows
     << " rows in [sweep.csv](sweep.csv). Distances are the oracle's exact ones for the double-precision poses "
        "(doubles stop near 1e-33). Plots show the worst over the directions of each family; non-finite results "
        "are counted and left out.\n\n";
  md << "| approach | directions | poses |\n|---|---|---|\n";
  for (const Approach* a : approaches)
    md << "| `" << a->info.name << "` | " << a->info.description << " | " << a->directions.size() * targets.size()
       << " |\n";
  auto table = [&](const std::string& title, auto cell) {
    md << "\n## " << title << "\n\n| approach |";
    for (const std::string& n : impl_names) md << " " << n << " |";
    md << "\n|---|";
    for (std::size_t j = 0; j < impls.size(); ++j) md << "---|";
    md << "\n";
    for (std::size_t a = 0; a < approaches.size(); ++a) {
      md << "| " << approaches[a]->info.name << " |";
      for (std::size_t j = 0; j < impls.size(); ++j) md << " " << cell(tallies[a][j]) << " |";
      md << "\n";
    }
  };
  table("Worst Jacobian error by output block (at 1 - |a_x|)", [](const Tally& t) {
    return t.rows > t.non_finite ? sci(t.max_jacobian_error, 1) + " (" + sci(t.at_distance, 0) + ")" : "-";
  });
  table("Worst rotation error of the returned pose, in u",
        [](const Tally& t) { return t.rows > t.non_finite ? fixed(t.max_rotation_ulps, 1) : "-"; });
  table("Non-finite results (of them flagged singular) / status singular", [](const Tally& t) {
    return std::to_string(t.non_finite) + " (" + std::to_string(t.non_finite_singular) + ") / " +
           std::to_string(t.singular);
  });
  md << "\n";
  for (const std::string& f : plot_files) md << "![" << f << "](" << f << ")\n\n";
  for (const std::string& m : plot_messages) md << "Plot skipped: " << m << "\n\n";
  md << "## Columns of sweep.csv\n\n| column | what |\n|---|---|\n";
  for (const auto& [name, what] : sweep_columns())
    if (!what.empty()) md << "| `" << name << "` | " << what << " |\n";
  {
    std::ofstream md_file(options.directory / "sweep.md");
    md_file << md.str();
    if (!md_file) {
      errors << "ominus sweep: cannot write " << (options.directory / "sweep.md").string() << "\n";
      return 1;
    }
  }

  out << "ominus sweep: " << points.size() << " poses x " << impls.size() << " implementations = " << rows
      << " rows in " << csv_path.string() << " (" << fixed(seconds, 1) << " s)\n";
  for (std::size_t j = 0; j < impls.size(); ++j) {
    Tally all;
    for (std::size_t a = 0; a < approaches.size(); ++a) {
      const Tally& t = tallies[a][j];
      all.rows += t.rows;
      all.singular += t.singular;
      all.non_finite += t.non_finite;
      all.non_finite_singular += t.non_finite_singular;
      if (t.max_jacobian_error > all.max_jacobian_error) {
        all.max_jacobian_error = t.max_jacobian_error;
        all.at_distance = t.at_distance;
      }
      all.max_rotation_ulps = std::max(all.max_rotation_ulps, t.max_rotation_ulps);
    }
    out << "  " << impls[j]->name << ": worst J error " << sci(all.max_jacobian_error, 1) << " (at 1-|a_x| "
        << sci(all.at_distance, 0) << "), worst rotation " << fixed(all.max_rotation_ulps, 1) << " u, "
        << all.non_finite << " non-finite (" << all.non_finite_singular << " flagged singular), " << all.singular
        << " singular\n";
  }
  for (const std::string& f : plot_files) out << "  plot: " << (options.directory / f).string() << "\n";
  for (const std::string& m : plot_messages) out << "  plot skipped: " << m << "\n";
  if (!options.plots) out << "  plots not asked for (--no-plots)\n";
  return 0;
}

void add_sweep_subcommand(CLI::App& app) {
  std::string description =
      "Walk every implementation toward gimbal lock on a log grid of the distance 1 - |a_x| (= 1 - |sin theta| of\n"
      "  the pitch that tends to +-pi/2), from several families and directions of approach, both poles, each\n"
      "  point against the oracle.  Writes DIR/sweep.csv, DIR/sweep.md and (with gnuplot) DIR/sweep-jacobian.png,\n"
      "  sweep-norm.png, sweep-rotation.png.  Approaches:\n";
  for (const ApproachInfo& a : sweep_approaches())
    description += "    " + std::string(a.name) + ": " + std::string(a.description) + "\n";
  description += "  Columns of sweep.csv:\n";
  for (const auto& [name, what] : sweep_columns())
    if (!what.empty()) description += "    " + std::string(name) + ": " + std::string(what) + "\n";
  auto* command = app.add_subcommand("sweep", description);
  auto options = std::make_shared<SweepOptions>();
  command->add_option("--impl", options->implementations, "Implementations (repeat, or a comma list; default: all)")
      ->delimiter(',');
  command->add_option("--approach", options->approaches, "Families of approach (repeat, or a comma list; default: all)")
      ->delimiter(',');
  command->add_option("--from", options->from, "Grid start, a distance 1 - |a_x|")->capture_default_str();
  command->add_option("--to", options->to, "Grid end (doubles reach about 1e-33)")->capture_default_str();
  command->add_option("--points-per-decade", options->points_per_decade, "Grid points per decade of 1 - |a_x|")
      ->capture_default_str();
  command->add_option("--out", options->directory, "Directory for sweep.csv, sweep.md and the plots")
      ->capture_default_str();
  command->add_flag("--progress", options->progress, "Show progress on stderr (the default on a terminal)");
  command->add_flag("!--no-plots", options->plots, "Write the CSV only");
  command->add_option("--gnuplot", options->gnuplot, "The gnuplot program")->capture_default_str();
  command->add_option("--threads", options->threads, "Worker threads (0: one per hardware thread)")
      ->capture_default_str();
  command->callback([options] { throw CLI::RuntimeError(sweep(*options, std::cout, std::cerr)); });
}

}  // namespace ominus::cli
