#!/usr/bin/env bash
# The speed half of the regression gate, end to end on real benchmarks: a
# baseline from three runs, then 5 unchanged reruns that must pass, then a run
# with a real 30 % slowdown of analytic (ominus_bench --slow-down) that must
# fail, naming the slowed benchmark.  (20 % read +12 % to +22 % on this shared
# machine, whose paired ratios have two levels ~5 % apart: too close to the
# 10 % tolerance to be caught every time.)
#   bench/gate_speed_test.sh OMINUS OMINUS_BENCH ACCURACY_BASELINE WORK_DIR
set -euo pipefail
ominus=$1 bench=$2 accuracy_baseline=$3 work=$4
rm -rf "$work" && mkdir -p "$work/baseline"
cp "$accuracy_baseline" "$work/baseline/accuracy.csv"

# analytic, kinematic and simd, each paired with its floor, on 1 thread, 5 repetitions interleaved.
run_bench() {
  "$bench" --benchmark_filter='^paired/(analytic|kinematic|simd)/pose\+J/real_time/threads:1$' \
    --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true \
    --benchmark_min_time=0.2 --benchmark_out="$work/$1.json" --benchmark_out_format=json "${@:2}" >/dev/null
}
gate() {
  "$ominus" gate --baseline "$work/baseline" --sequence xyz --samples 1000 --no-mutation --bench "$work/$1.json" \
    --out "$work/$1" "${@:2}" 2>/dev/null
}

# One attempt of the whole protocol; a shared machine's pace can change by 20 %
# for a minute (one baseline run at 1.06 where the others read 0.82-0.89 made a
# 30 % slowdown look like +3 %), so the test passes when either of two attempts
# does, each from a baseline of its own.
attempt() {
  # The baseline from 3 runs, each ratio the highest (as scripts/record-speed-baseline does).
  for i in 1 2 3; do run_bench "base$i"; done
  "$ominus" gate --baseline "$work/baseline" --sequence xyz --samples 1000 --no-mutation --bench "$work/base1.json" \
    --baseline-runs "$work/base2.json" "$work/base3.json" --update-baseline --out "$work/base" 2>/dev/null
  for i in 1 2 3 4 5; do
    run_bench "rerun$i"
    if ! gate "rerun$i"; then
      echo "unchanged rerun $i failed the gate:"; cat "$work/rerun$i/gate.md"; return 1
    fi
    grep 'paired/analytic/pose+J' "$work/rerun$i/gate.md" || true
  done

  run_bench slowed --slow-down=analytic:1.3
  status=0
  gate slowed || status=$?
  if [[ $status != 1 ]]; then echo "the gate did not fail on a 30 % slowdown of analytic (exit $status)"; return 1; fi
  regressions() { awk '/^### /{on = /Regressions/} on' "$1"; }
  if ! regressions "$work/slowed/gate.md" | grep -q '^| paired/analytic/pose+J, 1 thread'; then
    echo "the slowed benchmark is not among the regressions:"; cat "$work/slowed/gate.md"; return 1
  fi
  regressions "$work/slowed/gate.md"
  echo "speed gate: 5 unchanged reruns pass, a 30 % slowdown of analytic fails"
}

for try in 1 2; do
  if attempt; then exit 0; fi
  echo "attempt $try failed"
done
exit 1
