// Instructions per pose, for the gate's deterministic speed signal: N generic
// poses (inputs.hpp) through one implementation's entry -- (-)t with J by its
// batch entry (inverse_many), or (+) with J1 and J2 by its (compose_many) --
// under callgrind, which counts only the measured loop: not the set-up, the
// tables' initialisation or the warm-up run before it.  Instructions per
// pose = the run's Ir / N.  Without valgrind the client requests do nothing.
//   valgrind --tool=callgrind --instr-atstart=no --collect-atstart=no
//       ominus_instruction_counts --impl NAME --op inverse|compose [--poses N] [--slow-down=NAME:FACTOR]
//   ominus_instruction_counts --list        every (implementation, operation) there is to count
// bench/instruction_counts.sh runs it over the registry and writes the gate's CSV.
#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#else  // no valgrind (Debian's package `valgrind` has the header): nothing to count, the loop still runs
#define CALLGRIND_START_INSTRUMENTATION
#define CALLGRIND_STOP_INSTRUMENTATION
#define CALLGRIND_TOGGLE_COLLECT
#endif

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "inputs.hpp"
#include "ominus/implementation.hpp"
#include "ominus/simd.hpp"

namespace {

using namespace ominus;

struct Work {
  const Implementation* impl;
  bool compose;
  std::size_t poses;  // counted
  std::size_t extra;  // processed on top under --slow-down, not counted
  std::vector<Pose> t1 = bench::generic_poses(0), t2 = bench::generic_poses(1);
  std::vector<PoseResult> out = std::vector<PoseResult>(bench::kBatch);
  std::vector<Jacobian> J1 = std::vector<Jacobian>(bench::kBatch), J2 = std::vector<Jacobian>(bench::kBatch);

  void run() {
    for (const std::size_t n : {poses, extra}) {
      if (n == 0) continue;
      if (compose)
        impl->compose_many(std::span(t1).first(n), std::span(t2).first(n), std::span(out).first(n),
                           std::span(J1).first(n), std::span(J2).first(n));
      else
        impl->inverse_many(std::span(t1).first(n), std::span(out).first(n), std::span(J1).first(n));
    }
  }
};

int usage() {
  std::fprintf(stderr,
               "usage: ominus_instruction_counts --impl NAME --op inverse|compose [--poses N<=%zu] "
               "[--slow-down=NAME:FACTOR]\n       ominus_instruction_counts --list\n",
               bench::kBatch);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string name, op = "inverse";
  std::size_t poses = bench::kBatch;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--list") {
      for (const Implementation* impl : registry()) {
        std::printf("%.*s inverse\n", static_cast<int>(impl->name.size()), impl->name.data());
        if (impl->compose != nullptr)
          std::printf("%.*s compose\n", static_cast<int>(impl->name.size()), impl->name.data());
      }
      return 0;
    }
    if (arg.rfind("--slow-down=", 0) == 0) {
      if (!bench::parse_slow_down(arg.substr(12))) return 2;
    } else if (arg == "--impl" && i + 1 < argc) {
      name = argv[++i];
    } else if (arg == "--op" && i + 1 < argc) {
      op = argv[++i];
    } else if (arg == "--poses" && i + 1 < argc) {
      poses = std::stoul(argv[++i]);
    } else {
      return usage();
    }
  }
  const Implementation* impl = find_implementation(name);
  if (impl == nullptr || (op != "inverse" && op != "compose") || poses == 0 || poses > bench::kBatch) return usage();
  if (op == "compose" && impl->compose == nullptr) {
    std::fprintf(stderr, "%s has no (+)\n", name.c_str());
    return 2;
  }

  Work work{impl, op == "compose", poses, bench::extra_poses(impl, poses)};
  work.run();  // warm-up: lazy tables, symbol binding, the SIMD level's choice
  CALLGRIND_START_INSTRUMENTATION;
  CALLGRIND_TOGGLE_COLLECT;
  work.run();
  CALLGRIND_TOGGLE_COLLECT;
  CALLGRIND_STOP_INSTRUMENTATION;

  double sum = 0;  // the results are used: no call is dead
  for (std::size_t i = 0; i < poses; ++i) sum += work.out[i].pose[3] + work.J1[i](0, 0);
  const std::string_view level = simd::to_string(simd::active_level());
  std::printf("%s %s %zu poses, simd level %.*s (checksum %.17g)\n", name.c_str(), op.c_str(), poses,
              static_cast<int>(level.size()), level.data(), sum);
  return 0;
}
