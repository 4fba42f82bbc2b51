#!/usr/bin/env bash
# Builds ominus with an out-of-tree implementation and checks that it joins
# the registry, the properties and the gate (the gate must fail: the example
# is the paper's printed, wrong, form).  Used by ctest in the main preset.
#   examples/bring_your_own.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
source_dir=$1 build_dir=$2
cmake -S "$source_dir" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DOMINUS_BUILD_BENCHMARKS=OFF -DOMINUS_BUILD_TESTS=OFF -DOMINUS_WITH_PEERS=OFF \
  -DOMINUS_EXTRA_IMPLEMENTATIONS="$source_dir/examples/paper_as_printed.cpp" >/dev/null
cmake --build "$build_dir" --target ominus -j "$(nproc)" >/dev/null
"$build_dir/cli/ominus" list | grep -qx paper_as_printed
status=0
(cd "$build_dir" && cli/ominus gate --baseline "$source_dir/reports/baseline" --samples 2000 --no-mutation \
  --out byo-gate 2>/dev/null) || status=$?
[[ $status == 1 ]] || { echo "expected the gate to fail (exit 1), got $status"; exit 1; }
gate="$build_dir/byo-gate/gate.md"
grep -q '^| inverse_matches_oracle/paper_as_printed ' "$gate" || { echo "no property failure of paper_as_printed in $gate"; exit 1; }
if grep '^| [a-z_]*/\(reference\|analytic\) ' "$gate"; then echo "a registered implementation failed"; exit 1; fi
echo "bring your own implementation: paper_as_printed is registered, checked, and rejected by the gate"
