#!/usr/bin/env bash
# Every property failure prints its seed and a reproduce string, and the
# reproduce string replays the same counterexample (README, "Reproducing a
# failure").  Runs replay_demo, which fails on a mutant on purpose.
#   props/replay_test.sh REPLAY_DEMO_BINARY
set -euo pipefail
demo=$1
if first=$(RC_PARAMS="seed=7" "$demo" 2>&1); then
  echo "the demo property did not fail"; exit 1
fi
grep -q "Using configuration: seed=7" <<<"$first" || { echo "no seed printed:"; echo "$first"; exit 1; }
reproduce=$(grep -o 'RC_PARAMS="reproduce=[^"]*"' <<<"$first" | head -1 | sed 's/^RC_PARAMS="//; s/"$//')
[[ -n $reproduce ]] || { echo "no reproduce string printed:"; echo "$first"; exit 1; }
counterexample=$(grep -F '[x y z psi theta phi] =' <<<"$first" | head -1)
[[ -n $counterexample ]] || { echo "no counterexample printed:"; echo "$first"; exit 1; }
if replay=$(RC_PARAMS="$reproduce" "$demo" 2>&1); then
  echo "the replay did not fail"; exit 1
fi
grep -qF "$counterexample" <<<"$replay" || { echo "the replay found another counterexample:"; echo "$replay"; exit 1; }
echo "seed 7 failed at $counterexample"
echo "and RC_PARAMS=\"${reproduce:0:40}...\" replays it"
