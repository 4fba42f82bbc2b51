#!/bin/sh
# gate.junit_names_stable: two runs of the gate (each with its own fresh
# seed) name their JUnit test cases alike, so that a CI system can follow
# each test's history; the seeds are the properties suite's <property>s.
#   gate_junit_names_test.sh WORK_DIR OMINUS gate ARGS...
set -eu
work=$1
shift
rm -rf "$work" && mkdir -p "$work"
names() { grep -o '<testcase classname="[^"]*" name="[^"]*"' "$1" | sort; }
for run in 1 2; do
  "$@" --out "$work/$run" --junit "$work/$run.xml" 2>"$work/$run.err" ||
    { echo "FAIL: run $run of the gate failed:"; cat "$work/$run.err"; exit 1; }
  grep -q '<property name="fresh_seed" value="[0-9]*"/>' "$work/$run.xml" ||
    { echo "FAIL: run $run records no fresh seed"; exit 1; }
done
names "$work/1.xml" >"$work/1.names"
names "$work/2.xml" >"$work/2.names"
[ -s "$work/1.names" ] || { echo "FAIL: no test case"; exit 1; }
if ! diff "$work/1.names" "$work/2.names" >"$work/diff"; then
  echo "FAIL: the test names differ between two runs:"; head -n 20 "$work/diff"; exit 1
fi
echo "two runs, $(wc -l <"$work/1.names") test cases named alike"
