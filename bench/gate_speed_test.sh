#!/usr/bin/env bash
# The speed half of the regression gate, end to end on real benchmarks: a
# baseline from one run, then 5 unchanged reruns that must pass, then a run
# with a real 20 % slowdown of analytic (ominus_bench --slow-down) that must
# fail, naming the slowed benchmark.
#   bench/gate_speed_test.sh OMINUS OMINUS_BENCH ACCURACY_BASELINE WORK_DIR
set -euo pipefail
ominus=$1 bench=$2 accuracy_baseline=$3 work=$4
rm -rf "$work" && mkdir -p "$work/baseline"
cp "$accuracy_baseline" "$work/baseline/accuracy.csv"

# analytic and kinematic, each paired with the scalar floor, on 1 thread, 5 repetitions interleaved.
run_bench() {
  "$bench" --benchmark_filter='^paired/(analytic|kinematic)/pose\+J/real_time/threads:1$' \
    --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true \
    --benchmark_min_time=0.2 --benchmark_out="$work/$1.json" --benchmark_out_format=json "${@:2}" >/dev/null
}
gate() {
  "$ominus" gate --baseline "$work/baseline" --samples 1000 --no-mutation --bench "$work/$1.json" \
    --out "$work/$1" "${@:2}" 2>/dev/null
}

run_bench base
gate base --update-baseline
for i in 1 2 3 4 5; do
  run_bench "rerun$i"
  if ! gate "rerun$i"; then
    echo "unchanged rerun $i failed the gate:"; cat "$work/rerun$i/gate.md"; exit 1
  fi
  grep 'paired/analytic/pose+J' "$work/rerun$i/gate.md" || true
done

run_bench slowed --slow-down=analytic:1.2
status=0
gate slowed || status=$?
if [[ $status != 1 ]]; then echo "the gate did not fail on a 20 % slowdown of analytic (exit $status)"; exit 1; fi
regressions() { awk '/^### /{on = /Regressions/} on' "$1"; }
if ! regressions "$work/slowed/gate.md" | grep -q '^| paired/analytic/pose+J, 1 thread'; then
  echo "the slowed benchmark is not among the regressions:"; cat "$work/slowed/gate.md"; exit 1
fi
regressions "$work/slowed/gate.md"
echo "speed gate: 5 unchanged reruns pass, a 20 % slowdown of analytic fails"
