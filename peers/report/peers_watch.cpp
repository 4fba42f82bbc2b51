#include "peers_watch.hpp"

#include <limits>
#include <string>

namespace ominus::peer {

verify::WatchTable watch_table(const PeersResults& results) {
  verify::WatchTable watch;
  for (const Verdict& v : results.verdicts)
    if (!v.not_applicable)
      watch[{v.peer->name, std::string(v.property->name)}] = {v.outcome.passed,
                                                              std::numeric_limits<double>::quiet_NaN()};
  for (std::size_t i = 0; i < results.measured.size(); ++i) {
    const props::Subject* s = results.measured[i];
    const verify::Accuracy& a = results.generic_accuracy[i];
    watch[{s->name, "max rotation error on generic poses [u]"}] = {true, a.max_rotation_ulps};
    if (s->has_jacobian)
      watch[{s->name, "max J error by output block on generic poses"}] = {true, a.max_jacobian_block};
  }
  if (!results.compose) return watch;
  const ComposeResults& compose = *results.compose;
  for (std::size_t i = 0; i < compose.composing.size(); ++i) {
    const props::Subject* s = compose.composing[i];
    const verify::ComposeAccuracy& a = compose.generic_accuracy[i];
    watch[{s->name, "(+) max rotation error on generic pairs [u]"}] = {true, a.max_rotation_ulps};
    if (!s->has_jacobian) continue;
    watch[{s->name, "(+) max J1 error by output block on generic pairs"}] = {true, a.max_J1_block};
    watch[{s->name, "(+) max J2 error by output block on generic pairs"}] = {true, a.max_J2_block};
  }
  return watch;
}

BaselineComparison compare_with_baseline(const verify::WatchTable& watch,
                                         const std::optional<std::filesystem::path>& baseline, bool update) {
  BaselineComparison comparison;
  if (!baseline) return comparison;
  comparison.file = *baseline / "peers.csv";
  if (update) {
    verify::write_watch_csv(comparison.file, watch);
    comparison.kind = BaselineComparison::Kind::recorded;
  } else {
    comparison.changes = verify::compare_watch(verify::read_watch_csv(comparison.file), watch);
    comparison.kind = BaselineComparison::Kind::compared;
  }
  return comparison;
}

}  // namespace ominus::peer
