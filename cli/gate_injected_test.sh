#!/bin/sh
# gate.catches_injected_*: the gate, run with analytic replaced by one of its
# mutants, must fail; gate.md must name the regressed accuracy cell; the JUnit
# XML must be valid against cli/junit.xsd and hold the failing property by
# name; and the replay command gate.md prints must reproduce the failure.
#   gate_injected_test.sh JUNIT_XSD MUTANT PROPERTY CELL_PATTERN OMINUS gate ARGS...
set -eu
xsd=$1 mutant=$2 property=$3 cell=$4
shift 4
out=gate-injected-$mutant
rm -rf "$out"
if "$@" --out "$out" --inject "analytic=$mutant" --junit "$out/gate.xml"; then
  echo "FAIL: the gate passed analytic=$mutant"
  exit 1
fi
grep -q "$cell" "$out/gate.md" || { echo "FAIL: gate.md names no regression matching '$cell'"; exit 1; }
xmllint --noout --schema "$xsd" "$out/gate.xml"
grep -A1 "name=\"${property}__analytic (fixed seed)\"" "$out/gate.xml" | grep -q '<failure' ||
  { echo "FAIL: gate.xml does not show ${property}__analytic failing"; exit 1; }
replay=$(grep -o 'replay: `[^`]*`' "$out/gate.md" | head -n 1 | sed 's/^replay: `//; s/`$//')
echo "replaying: $replay"
case $replay in *"--inject analytic=$mutant"*) ;; *) echo "FAIL: the replay line drops --inject"; exit 1 ;; esac
if sh -c "$replay" > "$out/replay.txt" 2>&1; then
  echo "FAIL: the replay command passed"
  exit 1
fi
grep -q 'Falsifiable after' "$out/replay.txt" || { echo "FAIL: the replay printed no counterexample"; exit 1; }
echo "gate failed as it must; gate.xml is valid JUnit; the replay reproduces the failure"
