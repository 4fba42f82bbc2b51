#!/usr/bin/env bash
# The instruction half of the speed gate, end to end under valgrind: a
# baseline of analytic's counts on 256 poses, an unchanged rerun that must
# count exactly the same and pass, then a run with 5 % more work in analytic
# (--slow-down=analytic:1.05: more poses processed, the same 256 counted)
# that must fail, naming both of its counts.  Exit 77 (skipped) without valgrind.
#   bench/gate_instructions_test.sh OMINUS DRIVER ACCURACY_BASELINE WORK_DIR
set -euo pipefail
ominus=$1 driver=$2 accuracy_baseline=$3 work=$4
here=$(dirname "$0")
command -v valgrind >/dev/null || { echo "valgrind is not installed: skipped"; exit 77; }
rm -rf "$work" && mkdir -p "$work/baseline"
cp "$accuracy_baseline" "$work/baseline/accuracy.csv"

counts() { "$here/instruction_counts.sh" "$driver" "$work/$1.csv" --impl analytic --poses 256 "${@:2}"; }
gate() {
  "$ominus" gate --baseline "$work/baseline" --impl analytic --sequence xyz --samples 300 --no-mutation \
    --instructions "$work/$1.csv" --out "$work/$1" "${@:2}" 2>/dev/null
}

counts base
gate base --update-baseline
counts rerun
if ! diff "$work/base.csv" "$work/rerun.csv"; then echo "an unchanged rerun counted otherwise"; exit 1; fi
if ! gate rerun; then echo "an unchanged rerun failed the gate:"; cat "$work/rerun/gate.md"; exit 1; fi

counts slowed --slow-down=analytic:1.05
status=0
gate slowed --junit "$work/slowed.xml" || status=$?
if [[ $status != 1 ]]; then echo "the gate did not fail on 5 % more work in analytic (exit $status)"; exit 1; fi
regressions() { awk '/^### /{on = /Regressions/} on' "$1"; }
for subject in 'instructions/analytic/inverse+J' 'instructions/analytic/compose+J1,J2'; do
  if ! regressions "$work/slowed/gate.md" | grep -qF "| $subject |"; then
    echo "$subject is not among the regressions:"; cat "$work/slowed/gate.md"; exit 1
  fi
  grep -A1 -F "name=\"$subject\"" "$work/slowed.xml" | grep -q '<failure' ||
    { echo "the JUnit XML does not show $subject failing"; exit 1; }
done
regressions "$work/slowed/gate.md"
echo "instruction gate: an unchanged rerun counts the same and passes, 5 % more work in analytic fails"
