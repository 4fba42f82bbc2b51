#!/usr/bin/env bash
# Soak runs split across machines with GoogleTest sharding (scripts/soak):
# two shards of BINARY, at a few cases each, together run every test
# exactly once.
#   props/sharding_test.sh BINARY FILTER
set -euo pipefail
binary=$1 filter=$2
expected=$("$binary" --gtest_filter="$filter" --gtest_list_tests |
  awk '/^[^ ]/ {suite = $1} /^  / {print suite $1}' | sort)
ran=""
for index in 0 1; do
  log=$(GTEST_TOTAL_SHARDS=2 GTEST_SHARD_INDEX=$index RC_PARAMS="seed=1 max_success=3" \
    "$binary" --gtest_filter="$filter") || { echo "shard $index failed:"; echo "$log"; exit 1; }
  shard=$(grep -F '[ RUN      ]' <<<"$log" | awk '{print $4}' || true)
  [[ -n $shard ]] || { echo "shard $index ran no test"; exit 1; }
  echo "shard $index of 2: $(wc -l <<<"$shard") tests"
  ran+="$shard"$'\n'
done
if ! diff <(echo "$expected") <(grep . <<<"$ran" | sort); then
  echo "the shards did not run every test exactly once (diff: listed < > ran)"; exit 1
fi
echo "together: $(wc -l <<<"$expected") tests, each exactly once"
