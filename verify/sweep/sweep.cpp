#include "sweep/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <optional>
#include <ostream>
#include <sstream>
#include <thread>
#include <tuple>

#include "error_model.hpp"
#include "generators.hpp"
#include "io/csv.hpp"
#include "io/output_file.hpp"
#include "io/progress.hpp"
#include "ominus/implementation.hpp"
#include "ominus/oracle_jet.hpp"
#include "report/report_format.hpp"
#include "sweep/approaches.hpp"
#include "sweep/plot.hpp"

namespace ominus::verify {
namespace {

// One point of the sweep: the input pose, or for (+) the pair (pose, pose2).
struct SweepPoint {
  const Approach* approach;
  const Direction* direction;
  int step;
  double target;
  Pose pose;
  Pose pose2 = Pose::Constant(std::numeric_limits<double>::quiet_NaN());
};

// What the oracle says about a point: (-)t and J, or t1 (+) t2, J1 and J2.
struct Truth {
  Pose pose;
  Jacobian J, J2;
  double cos_pitch;
  double distance;       // of the lock approached
  int pole;              // sign of the pitch that approaches +-pi/2
  double condition;      // of J(-); NaN for (+), which has none derived
  double jacobian_norm;  // |J|_F, or |[J1 J2]|_F
};

// Whether an implementation offers (+) in the sequence, and its entries there.
bool has_compose_in(const Implementation& impl, Sequence sequence) {
  return impl.compose != nullptr && (sequence == impl.sequence || impl.compose_in_sequence != nullptr);
}
PoseResult inverse_in(const Implementation& impl, Sequence sequence, const Pose& t, Jacobian* J) {
  return sequence == impl.sequence ? impl.inverse(t, J) : impl.inverse_in_sequence(t, sequence, J);
}
PoseResult compose_in(const Implementation& impl, Sequence sequence, const Pose& t1, const Pose& t2, Jacobian* J1,
                      Jacobian* J2) {
  return sequence == impl.sequence ? impl.compose(t1, t2, J1, J2) : impl.compose_in_sequence(t1, t2, sequence, J1, J2);
}
bool declares(const Implementation& impl, Sequence sequence) {
  const std::vector<Sequence> declared = sequences_of(impl);
  return std::find(declared.begin(), declared.end(), sequence) != declared.end();
}

// Whether an implementation is measured on an approach: every one on (-)t,
// those with a (+) in the sequence on (+).
bool measured_on(const Approach& approach, const Implementation& impl, Sequence sequence) {
  return !approach.compose || has_compose_in(impl, sequence);
}

// One implementation at one point.
struct Measured {
  bool applies = true;  // false: a (+) point and an implementation without (+)
  Status status;
  double cos_pitch;
  bool finite;
  // For (+) the worse of J1's and J2's errors, and the norm of [J1 J2].
  double jacobian_error, jacobian_frobenius_error, jacobian_norm, rotation_ulps, translation_ulps;
};

Truth truth_at(const SweepPoint& point, Sequence sequence) {
  Truth t;
  if (point.approach->compose) {
    const oracle::Compose c = oracle::compose(point.pose, point.pose2, sequence);
    t.pose = c.pose, t.J = c.J_compose_t1, t.J2 = c.J_compose_t2, t.cos_pitch = c.cos_pitch;
    t.condition = std::numeric_limits<double>::quiet_NaN();
    t.jacobian_norm = std::hypot(t.J.norm(), t.J2.norm());
  } else {
    const oracle::Inverse i = oracle::inverse(point.pose, sequence);
    t.pose = i.pose, t.J = i.J_inv_t, t.cos_pitch = i.cos_pitch;
    t.condition = props::jacobian_condition(point.pose, t.cos_pitch);
    t.jacobian_norm = t.J.norm();
  }
  if (point.approach->input_lock) {
    using std::abs;
    const double cos_input = static_cast<double>(abs(cos(detail::oracle::Real(point.pose[kPitch]))));
    t.distance = props::lock_distance(cos_input);
    t.pole = point.pose[kPitch] > 0 ? 1 : -1;
  } else {
    t.distance = props::lock_distance(t.cos_pitch);
    // The pole: the sign of a Tait-Bryan a2, or which lock value of a proper one.
    t.pole = (sequence.proper() ? std::cos(t.pose[kPitch]) : t.pose[kPitch]) > 0 ? 1 : -1;
  }
  return t;
}

Measured measure(const Implementation& impl, Sequence sequence, const SweepPoint& point, const Truth& truth) {
  Measured m;
  const bool compose = point.approach->compose;
  if (!measured_on(*point.approach, impl, sequence)) {
    m.applies = false;
    return m;
  }
  Jacobian J, J2 = Jacobian::Zero();
  const PoseResult r = compose ? compose_in(impl, sequence, point.pose, point.pose2, &J, &J2)
                               : inverse_in(impl, sequence, point.pose, &J);
  m.status = r.status;
  m.cos_pitch = r.cos_pitch;
  // A value-only implementation (a peer) is judged on its pose: its J columns are NaN.
  m.finite = r.pose.allFinite() && ((J.allFinite() && J2.allFinite()) || !impl.has_jacobian);
  const double u = props::kUnitRoundoff;
  const double translation_norm = point.pose.head<3>().norm() + (compose ? point.pose2.head<3>().norm() : 0.0);
  m.jacobian_error = props::relative_jacobian_error(J, truth.J, translation_norm);
  m.jacobian_frobenius_error = props::relative_frobenius_error(J, truth.J);
  m.jacobian_norm = J.norm();
  if (compose) {
    m.jacobian_error = std::max(m.jacobian_error, props::relative_jacobian_error(J2, truth.J2, translation_norm));
    m.jacobian_frobenius_error = std::max(m.jacobian_frobenius_error, props::relative_frobenius_error(J2, truth.J2));
    m.jacobian_norm = std::hypot(m.jacobian_norm, J2.norm());
  }
  m.rotation_ulps = props::rotation_error(r.pose, truth.pose, sequence) / u;
  m.translation_ulps = props::translation_error(r.pose, truth.pose, translation_norm) / u;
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
    if (!m.applies) return;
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
  void merge(const Tally& t) {
    rows += t.rows;
    singular += t.singular;
    non_finite += t.non_finite;
    non_finite_singular += t.non_finite_singular;
    non_finite_pose += t.non_finite_pose;
    if (t.max_jacobian_error > max_jacobian_error) {
      max_jacobian_error = t.max_jacobian_error;
      at_distance = t.at_distance;
    }
    max_rotation_ulps = std::max(max_rotation_ulps, t.max_rotation_ulps);
  }
};

std::string join(const std::vector<std::string>& names, const char* separator) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : separator) + n;
  return s;
}

// The value a log axis can show: exact zeros at the floor (the bottom of the axis).
double at_least(double v, double floor) { return std::isnan(v) || v >= floor ? v : floor; }

// What a sweep runs on, from the options.
struct Selection {
  std::vector<const Implementation*> impls;
  std::vector<const Approach*> approaches;
  std::vector<double> targets;  // the grid of 1 - |a_x|, from far to near
  Sequence sequence = kXyz;
};

bool applies(const Selection& s, std::size_t a, std::size_t j) {
  return measured_on(*s.approaches[a], *s.impls[j], s.sequence);
}

// The rows of sweep.csv: a point times the implementations measured there.
std::size_t row_count(const Selection& s, const std::vector<SweepPoint>& points) {
  std::size_t rows = 0;
  for (const SweepPoint& p : points)
    for (const Implementation* impl : s.impls) rows += measured_on(*p.approach, *impl, s.sequence);
  return rows;
}

// The selection, or a message on `errors` and nothing.
std::optional<Selection> select(const SweepOptions& options, std::ostream& errors) {
  Selection s;
  s.sequence = options.sequence;
  if (options.implementations.empty())
    for (const Implementation* i : registry())
      if (declares(*i, s.sequence)) s.impls.push_back(i);
  for (const std::string& name : options.implementations) {
    if (name == "peers" && !options.also_known.empty()) {  // every one the tool knows besides the registry
      for (const Implementation* other : options.also_known)
        if (declares(*other, s.sequence) && std::find(s.impls.begin(), s.impls.end(), other) == s.impls.end())
          s.impls.push_back(other);
      continue;
    }
    const Implementation* impl = find_implementation(name);
    for (const Implementation* other : options.also_known)
      if (impl == nullptr && other->name == name) impl = other;
    if (impl == nullptr) {
      std::vector<std::string> known, others;
      for (const Implementation* i : registry()) known.emplace_back(i->name);
      for (const Implementation* i : options.also_known) others.emplace_back(i->name);
      errors << "ominus sweep: unknown implementation '" << name << "' (registered: " << join(known, ", ")
             << (others.empty() ? "" : "; also: " + join(others, ", ")) << ")\n";
      return std::nullopt;
    }
    if (!declares(*impl, s.sequence)) {
      errors << "ominus sweep: " << name << " does not declare the sequence " << name_of(s.sequence) << "\n";
      return std::nullopt;
    }
    if (std::find(s.impls.begin(), s.impls.end(), impl) == s.impls.end()) s.impls.push_back(impl);
  }
  for (const std::string& name : options.approaches) {
    if (find_approach(name, s.sequence) == nullptr) {
      std::vector<std::string> known;
      for (const Approach& a : lock_approaches(s.sequence)) known.emplace_back(a.info.name);
      errors << "ominus sweep: unknown approach '" << name << "' (known: " << join(known, ", ") << ")\n";
      return std::nullopt;
    }
  }
  for (const Approach& a : lock_approaches(s.sequence))  // in their own order, whatever the order asked
    if (options.approaches.empty() ||
        std::find(options.approaches.begin(), options.approaches.end(), a.info.name) != options.approaches.end())
      s.approaches.push_back(&a);
  auto in_grid_range = [](double d) { return std::isfinite(d) && d > 0 && d < 1; };
  if (!in_grid_range(options.from) || !in_grid_range(options.to) || options.points_per_decade < 1) {
    errors << "ominus sweep: the grid needs 0 < --from, --to < 1 (distances 1 - |a_x|) and --points-per-decade >= 1\n";
    return std::nullopt;
  }
  s.targets = grid(options.from, options.to, options.points_per_decade);
  return s;
}

// Every point, what the oracle says there, and what each implementation returns.
struct Results {
  std::vector<SweepPoint> points;
  std::vector<Truth> truths;
  std::vector<std::vector<Measured>> measured;  // [point][implementation]
  std::vector<std::vector<Tally>> tallies;      // [approach][implementation]
};

// In parallel over the points (the oracle dominates the time), with progress on `errors`.
Results run(const Selection& s, const SweepOptions& options, std::ostream& errors) {
  Results r;
  for (const Approach* a : s.approaches)
    for (const Direction& d : a->directions)
      for (std::size_t k = 0; k < s.targets.size(); ++k) {
        const double delta = angle_for_distance(s.targets[k]);
        if (a->compose) {
          const auto [t1, t2] = d.pair_at(delta);
          r.points.push_back({a, &d, static_cast<int>(k), s.targets[k], t1, t2});
        } else {
          r.points.push_back({a, &d, static_cast<int>(k), s.targets[k], d.pose_at(delta)});
        }
      }
  r.truths.resize(r.points.size());
  r.measured.resize(r.points.size());
  std::atomic<std::size_t> next{0}, done{0};
  auto work = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < r.points.size();) {
      r.truths[i] = truth_at(r.points[i], s.sequence);
      for (const Implementation* impl : s.impls)
        r.measured[i].push_back(measure(*impl, s.sequence, r.points[i], r.truths[i]));
      done.fetch_add(1);
    }
  };
  {
    const unsigned threads = options.threads > 0 ? options.threads : std::max(1u, std::thread::hardware_concurrency());
    std::vector<std::jthread> workers;
    for (unsigned t = 0; t < threads; ++t) workers.emplace_back(work);
    Progress progress(errors, "ominus sweep", r.points.size(), options.progress || Progress::stderr_is_terminal());
    for (std::size_t shown = 0; shown < r.points.size();) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      const std::size_t now = done.load();
      progress.advance(now - shown);
      shown = now;
    }
    progress.finish();
  }
  r.tallies.assign(s.approaches.size(), std::vector<Tally>(s.impls.size()));
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    const auto a = static_cast<std::size_t>(std::find(s.approaches.begin(), s.approaches.end(), r.points[i].approach) -
                                            s.approaches.begin());
    for (std::size_t j = 0; j < s.impls.size(); ++j) r.tallies[a][j].add(r.measured[i][j], r.truths[i].distance);
  }
  return r;
}

void write_csv(const Selection& s, const Results& r, const std::filesystem::path& path) {
  OutputFile csv_file(path);
  std::string line;
  for (const auto& [name, what] : sweep_columns()) line += (line.empty() ? "" : ",") + std::string(name);
  csv_file << line << '\n';
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    const SweepPoint& p = r.points[i];
    const Truth& t = r.truths[i];
    std::string prefix = std::string(p.approach->info.name) + "," + p.direction->label + "," +
                         (t.pole > 0 ? "+1" : "-1") + "," + std::to_string(p.step);
    for (double v : {p.target, t.distance, t.cos_pitch}) {
      prefix += ',';
      append_short(prefix, v);
    }
    for (int c = 0; c < 6; ++c) {
      prefix += ',';
      append_exact(prefix, p.pose[c]);
    }
    for (std::size_t j = 0; j < s.impls.size(); ++j) {
      const Measured& m = r.measured[i][j];
      if (!m.applies) continue;
      line = prefix;
      line += ',';
      line += s.impls[j]->name;
      line += ',';
      line += to_string(m.status);
      line += m.finite ? ",1" : ",0";
      for (double v : {m.jacobian_error, m.jacobian_frobenius_error, t.condition,
                       m.jacobian_error / (t.condition * props::kUnitRoundoff), t.jacobian_norm, m.jacobian_norm,
                       m.rotation_ulps, m.translation_ulps, m.cos_pitch}) {
        line += ',';
        append_short(line, v);
      }
      for (int c = 0; c < 6; ++c) {  // t2 of (+), empty for (-)t
        line += ',';
        if (p.approach->compose) append_exact(line, p.pose2[c]);
      }
      csv_file << line << '\n';
    }
  }
  csv_file.close();
}

// Exact zeros drawn at the bottom of the log axes.
constexpr double kErrorFloor = 1e-18, kUlpsFloor = 0.1;

// The plots' data: one block per approach and implementation (gnuplot index approach * impls + impl), per grid
// step the worst over the approach's directions.
void write_plot_data(const Selection& s, const Results& r, const std::filesystem::path& path) {
  OutputFile dat(path);
  dat << "# Written by `ominus sweep` with sweep.csv. One block per approach and implementation (index = "
         "approach * "
      << s.impls.size()
      << " + implementation); per grid step the worst over the approach's directions and poles.\n"
         "# Exact zeros are written as the plots' floor ("
      << kErrorFloor << " relative, " << kUlpsFloor
      << " u); non-finite results are left out (nan when a step has none finite; the rotation needs only a finite "
         "pose).\n"
         "# step  distance_J  jacobian_error  distance_rotation  rotation_error_ulps  distance_first  "
         "jacobian_norm_first  oracle_norm_first  kappa_u_first\n";
  for (const Approach* approach : s.approaches) {
    for (std::size_t j = 0; j < s.impls.size(); ++j) {
      dat << "# " << approach->info.name << " " << s.impls[j]->name << "\n";
      for (std::size_t k = 0; k < s.targets.size(); ++k) {
        double x_J = std::nan(""), worst_J = std::nan(""), x_rotation = std::nan(""), worst_rotation = std::nan("");
        double x_first = std::nan(""), norm_first = std::nan(""), oracle_first = std::nan(""),
               kappa_u_first = std::nan("");
        for (std::size_t i = 0; i < r.points.size(); ++i) {
          if (r.points[i].approach != approach || r.points[i].step != static_cast<int>(k)) continue;
          const Measured& m = r.measured[i][j];
          const Truth& t = r.truths[i];
          if (!m.applies) continue;
          if (std::isnan(x_first)) {  // the approach's first direction
            x_first = t.distance;
            norm_first = m.finite ? m.jacobian_norm : std::nan("");
            oracle_first = t.jacobian_norm;
            kappa_u_first = t.condition * props::kUnitRoundoff;
          }
          if (m.finite && (std::isnan(worst_J) || m.jacobian_error > worst_J)) {
            worst_J = m.jacobian_error;
            x_J = t.distance;
          }
          if (std::isfinite(m.rotation_ulps) && (std::isnan(worst_rotation) || m.rotation_ulps > worst_rotation)) {
            worst_rotation = m.rotation_ulps;
            x_rotation = t.distance;
          }
        }
        std::string row = std::to_string(k);
        for (double v : {x_J, at_least(worst_J, kErrorFloor), x_rotation, at_least(worst_rotation, kUlpsFloor), x_first,
                         norm_first, oracle_first, kappa_u_first}) {
          row += ' ';
          append_short(row, v);
        }
        dat << row << '\n';
      }
      dat << "\n\n";
    }
  }
  dat.close();
}

struct Plots {
  std::vector<std::string> files, skipped;  // the PNGs drawn; why others were not
};

// gnuplot's warnings go to the job's stderr: with the curves that cannot
// have points (J of an implementation that gives none) left out, what it
// still says is worth reading.
Plots draw_plots(const Selection& s, const Results& r, const SweepOptions& options,
                 const std::filesystem::path& plot_data, std::ostream& errors) {
  const double x_left = std::min(1.0, s.targets.front() * 3), x_right = s.targets.back() / 30;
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
    f.columns = s.approaches.size() == 1 ? 1 : 2;
    for (std::size_t a = 0; a < s.approaches.size(); ++a) {
      Panel panel;
      panel.title = std::string(s.approaches[a]->info.name) + ": " +
                    std::to_string(s.approaches[a]->directions.size()) + " directions" +
                    (s.approaches[a]->input_lock ? " ({/Symbol q} = input pitch)" : "");
      curves_of(a, panel.curves);
      f.panels.push_back(std::move(panel));
    }
    return f;
  };
  // Implementations that share a value function give identical curves: the earlier ones are drawn wider,
  // so that each stays visible under the next.
  auto style = [&](std::size_t j) { return series_style(j, 1 + 0.35 * static_cast<double>(s.impls.size() - 1 - j)); };
  auto gives_j = [&](std::size_t a, std::size_t j) { return applies(s, a, j) && s.impls[j]->has_jacobian; };
  auto impl_title = [&](std::size_t a, std::size_t j, bool pose_only = false) {
    const int non_finite = pose_only ? r.tallies[a][j].non_finite_pose : r.tallies[a][j].non_finite;
    std::string title(s.impls[j]->name);
    if (non_finite > 0) title += " (" + std::to_string(non_finite) + " non-finite)";
    return title;
  };
  auto index = [&](std::size_t a, std::size_t j) { return static_cast<int>(a * s.impls.size() + j); };
  const Figure jacobian = figure(
      "Jacobian error vs distance to gimbal lock (worst over directions and poles; non-finite results not drawn)",
      "relative error of J, worst output block  (0 drawn at 10^{-18})", kErrorFloor,
      [&](std::size_t a, std::vector<Curve>& curves) {
        for (std::size_t j = 0; j < s.impls.size(); ++j)
          if (gives_j(a, j)) curves.push_back({impl_title(a, j), index(a, j), 2, 3, style(j)});
        if (!s.approaches[a]->compose)  // (+) has no condition number derived
          curves.push_back(
              {"{/Symbol k} u (first direction)", index(a, 0), 6, 9, "lines dt 2 lw 1.5 lc rgb '#444444'"});
      });
  const Figure rotation = figure(
      "Rotation error of the returned pose vs distance to gimbal lock (worst over "
      "directions and poles; non-finite poses not drawn)",
      "geodesic angle to the exact rotation, units of u = 2^{-53}  (0 drawn at 0.1)", kUlpsFloor,
      [&](std::size_t a, std::vector<Curve>& curves) {
        for (std::size_t j = 0; j < s.impls.size(); ++j)
          if (applies(s, a, j)) curves.push_back({impl_title(a, j, true), index(a, j), 4, 5, style(j)});
      });
  const Figure norm =
      figure("Frobenius norm of J vs distance to gimbal lock (first direction of each approach)",
             "Frobenius norm of the Jacobian (no units)", 0, [&](std::size_t a, std::vector<Curve>& curves) {
               curves.push_back({"oracle", index(a, 0), 6, 8, "lines lw 5 lc rgb '#bbbbbb'"});
               for (std::size_t j = 0; j < s.impls.size(); ++j)
                 if (gives_j(a, j)) curves.push_back({impl_title(a, j), index(a, j), 6, 7, style(j)});
             });
  bool any_j = false;
  for (std::size_t a = 0; a < s.approaches.size(); ++a)
    for (std::size_t j = 0; j < s.impls.size(); ++j) any_j = any_j || gives_j(a, j);
  Plots plots;
  for (const auto& [f, name, needs_j] :
       {std::tuple{&jacobian, "sweep-jacobian.png", true}, std::tuple{&norm, "sweep-norm.png", true},
        std::tuple{&rotation, "sweep-rotation.png", false}}) {
    if (needs_j && !any_j) {
      plots.skipped.push_back(std::string(name) + ": no implementation here gives J");
      continue;
    }
    const PlotOutcome outcome = draw(*f, options.directory / name, options.gnuplot);
    if (!outcome.warnings.empty()) errors << "ominus sweep: gnuplot on " << name << ":\n" << outcome.warnings;
    if (outcome.drawn)
      plots.files.emplace_back(name);
    else
      plots.skipped.push_back(outcome.message);
  }
  return plots;
}

std::string summary_markdown(const Selection& s, const Results& r, const SweepOptions& options, const Plots& plots,
                             double seconds) {
  std::vector<std::string> impl_names, approach_names;
  for (const Implementation* i : s.impls) impl_names.emplace_back(i->name);
  for (const Approach* a : s.approaches) approach_names.emplace_back(a->info.name);
  const std::size_t rows = row_count(s, r.points);
  std::ostringstream md;
  md << "# Sweep toward gimbal lock\n\n"
     << "Generated " << now_utc() << " by `ominus sweep --impl " << join(impl_names, ",") << " --approach "
     << join(approach_names, ",") << (s.sequence == kXyz ? "" : " --sequence " + name_of(s.sequence)) << " --from "
     << sci(s.targets.front(), 0) << " --to " << sci(s.targets.back(), 0) << " --points-per-decade "
     << options.points_per_decade << "` on " << machine_description() << ", in " << fixed(seconds, 1) << " s.\n\n"
     << (s.sequence == kXyz ? std::string()
                            : "Poses in the Euler-angle sequence " + name_of(s.sequence) +
                                  " (docs/design.md §12): the distance below is to its lock, 1 - |sin a2| (Tait-Bryan) "
                                  "or 1 - |cos a2| (proper Euler).\n\n")
     << "Each family of approach walks a log grid of the distance to the lock, 1 - |a_x| = 1 - |sin theta| of the "
        "pitch that tends to +-pi/2, from "
     << sci(s.targets.front(), 0) << " to " << sci(s.targets.back(), 0) << " (" << s.targets.size() << " steps, "
     << options.points_per_decade << " a decade), in several directions and at both poles: " << r.points.size()
     << " poses, each compared with the oracle, " << rows
     << " rows in [sweep.csv](sweep.csv). Distances are the oracle's exact ones for the double-precision poses "
        "(doubles stop near 1e-33). Plots show the worst over the directions of each family; non-finite results "
        "are counted and left out.\n\n";
  md << "| approach | directions | poses |\n|---|---|---|\n";
  for (const Approach* a : s.approaches)
    md << "| `" << a->info.name << "` | " << a->info.description << " | " << a->directions.size() * s.targets.size()
       << " |\n";
  auto table = [&](const std::string& title, auto cell) {
    md << "\n## " << title << "\n\n| approach |";
    for (const std::string& n : impl_names) md << " " << n << " |";
    md << "\n|---|";
    for (std::size_t j = 0; j < s.impls.size(); ++j) md << "---|";
    md << "\n";
    for (std::size_t a = 0; a < s.approaches.size(); ++a) {
      md << "| " << s.approaches[a]->info.name << " |";
      for (std::size_t j = 0; j < s.impls.size(); ++j)
        md << " " << (applies(s, a, j) ? cell(r.tallies[a][j], *s.impls[j]) : std::string("no (+)")) << " |";
      md << "\n";
    }
  };
  table("Worst Jacobian error by output block (at 1 - |a_x|)", [](const Tally& t, const Implementation& impl) {
    if (!impl.has_jacobian) return std::string("no J");
    return t.rows > t.non_finite ? sci(t.max_jacobian_error, 1) + " (" + sci(t.at_distance, 0) + ")" : "-";
  });
  table("Worst rotation error of the returned pose, in u", [](const Tally& t, const Implementation&) {
    return t.rows > t.non_finite_pose ? ulps_text(t.max_rotation_ulps) : "-";
  });
  table("Non-finite results (of them flagged singular) / status singular", [](const Tally& t, const Implementation&) {
    return std::to_string(t.non_finite) + " (" + std::to_string(t.non_finite_singular) + ") / " +
           std::to_string(t.singular);
  });
  md << "\n";
  for (const std::string& f : plots.files) md << "![" << f << "](" << f << ")\n\n";
  for (const std::string& m : plots.skipped) md << "Plot skipped: " << m << "\n\n";
  md << "## Columns of sweep.csv\n\n| column | what |\n|---|---|\n";
  for (const auto& [name, what] : sweep_columns())
    if (!what.empty()) md << "| `" << name << "` | " << what << " |\n";
  return md.str();
}

void print_summary(const Selection& s, const Results& r, const SweepOptions& options, const Plots& plots,
                   double seconds, std::ostream& out) {
  out << "ominus sweep: " << r.points.size() << " poses x " << s.impls.size()
      << " implementations (those with a (+) on its approaches) = " << row_count(s, r.points) << " rows in "
      << (options.directory / "sweep.csv").string() << " (" << fixed(seconds, 1) << " s)\n";
  for (std::size_t j = 0; j < s.impls.size(); ++j) {
    Tally all;
    for (std::size_t a = 0; a < s.approaches.size(); ++a) all.merge(r.tallies[a][j]);
    out << "  " << s.impls[j]->name << ": "
        << (s.impls[j]->has_jacobian
                ? "worst J error " + sci(all.max_jacobian_error, 1) + " (at 1-|a_x| " + sci(all.at_distance, 0) + ")"
                : std::string("value only (no J)"))
        << ", worst rotation " << ulps_text(all.max_rotation_ulps) << " u, " << all.non_finite << " non-finite ("
        << all.non_finite_singular << " flagged singular), " << all.singular << " singular\n";
  }
  for (const std::string& f : plots.files) out << "  plot: " << (options.directory / f).string() << "\n";
  for (const std::string& m : plots.skipped) out << "  plot skipped: " << m << "\n";
  if (!options.plots) out << "  plots not asked for (--no-plots)\n";
}

}  // namespace

const std::vector<std::pair<std::string_view, std::string_view>>& sweep_columns() {
  static const std::vector<std::pair<std::string_view, std::string_view>> columns = {
      {"approach",
       "family of approach (output_lock, pitch_family, roll_yaw_family, input_lock; (+): compose_output_lock, "
       "compose_pitch_sum)"},
      {"direction", "direction of approach within the family"},
      {"pole", "+1 or -1: the sign of the pitch that tends to +-pi/2 (the output's; the input's for input_lock)"},
      {"step", "index on the grid, 0 at --from"},
      {"target", "the grid value of 1 - |a_x| aimed at"},
      {"distance",
       "exact 1 - |a_x| of the lock approached, from the oracle (the input's 1 - |sin theta| for "
       "input_lock)"},
      {"cos_pitch", "exact c' = cos(theta') of the output ((-)t or t1 (+) t2), from the oracle"},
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
      {"x2",
       "x2, y2, z2, psi2, theta2, phi2: t2 of the (+) approaches (then x..phi are t1, the errors the worse of "
       "J1's and J2's, condition nan); empty for (-)t"},
      {"y2", ""},
      {"z2", ""},
      {"psi2", ""},
      {"theta2", ""},
      {"phi2", ""},
  };
  return columns;
}

int sweep(const SweepOptions& options, std::ostream& out, std::ostream& errors) {
  const auto started = std::chrono::steady_clock::now();
  const std::optional<Selection> selection = select(options, errors);
  if (!selection) return 2;
  const Results results = run(*selection, options, errors);

  try {
    const std::filesystem::path plot_data = options.directory / "sweep-plot.dat";
    write_csv(*selection, results, options.directory / "sweep.csv");
    write_plot_data(*selection, results, plot_data);
    const Plots plots = options.plots ? draw_plots(*selection, results, options, plot_data, errors) : Plots{};
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    write_output_file(options.directory / "sweep.md", summary_markdown(*selection, results, options, plots, seconds));
    print_summary(*selection, results, options, plots, seconds, out);
    return 0;
  } catch (const OutputError& e) {
    errors << "ominus sweep: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace ominus::verify
