#!/bin/sh
# gate.catches_injected_sign_error: the gate, run with one Jacobian entry of
# analytic sign-flipped, must fail; gate.md must name the Jacobian error; the
# JUnit XML must be valid against cli/junit.xsd and hold the failing property
# by name; and the replay command gate.md prints must reproduce the failure.
#   gate_injected_test.sh JUNIT_XSD OMINUS gate ARGS...
set -eu
xsd=$1
shift
out=gate-injected
rm -rf "$out"
if "$@" --out "$out" --inject analytic=analytic_sign_J45 --junit "$out/gate.xml"; then
  echo "FAIL: the gate passed an injected sign error"
  exit 1
fi
grep -q 'analytic, .*Jacobian error' "$out/gate.md" || { echo "FAIL: gate.md names no Jacobian error of analytic"; exit 1; }
xmllint --noout --schema "$xsd" "$out/gate.xml"
grep -A1 'name="inverse_matches_oracle__analytic (seed 1)"' "$out/gate.xml" | grep -q '<failure' ||
  { echo "FAIL: gate.xml does not show inverse_matches_oracle__analytic failing"; exit 1; }
replay=$(grep -o 'replay: `[^`]*`' "$out/gate.md" | head -n 1 | sed 's/^replay: `//; s/`$//')
echo "replaying: $replay"
case $replay in *"--inject analytic=analytic_sign_J45"*) ;; *) echo "FAIL: the replay line drops --inject"; exit 1 ;; esac
if sh -c "$replay" > "$out/replay.txt" 2>&1; then
  echo "FAIL: the replay command passed"
  exit 1
fi
grep -q 'Falsifiable after' "$out/replay.txt" || { echo "FAIL: the replay printed no counterexample"; exit 1; }
echo "gate failed as it must; gate.xml is valid JUnit; the replay reproduces the failure"
