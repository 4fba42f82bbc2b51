#!/usr/bin/env bash
# Instructions per pose of every registered implementation's (-)t with J and
# (+) with J1, J2 (where it has one), counted by callgrind over the measured
# loop of ominus_instruction_counts only -> the CSV of `ominus gate --instructions`.
#   bench/instruction_counts.sh DRIVER OUT.csv [--impl NAME,...] [--poses N] [--slow-down=NAME:FACTOR]
# callgrind rather than cachegrind: valgrind 3.19's cachegrind has no client
# requests, so it would count the set-up and the warm-up too.  No cache
# simulation: Ir alone is the signal, and the run stays ~50x native.
# OMINUS_SIMD_LEVEL defaults to avx2 here: valgrind does not decode AVX-512.
# numeric is capped at 256 poses (its finite differences cost ~100x
# analytic's); the others count 4096.  Two runs at a time: counts do not
# depend on the load.
set -euo pipefail
driver=$1 out=$2
shift 2
impls="" poses=4096 extra=()
while (($#)); do
  case $1 in
    --impl) impls=$2; shift 2 ;;
    --poses) poses=$2; shift 2 ;;
    --slow-down=*) extra+=("$1"); shift ;;
    *) echo "instruction_counts.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
command -v valgrind >/dev/null || { echo "instruction_counts.sh: valgrind is not installed (scripts/setup)" >&2; exit 77; }
export OMINUS_SIMD_LEVEL=${OMINUS_SIMD_LEVEL:-avx2}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

count() {  # IMPL OP N -> $work/IMPL.OP.row
  local impl=$1 op=$2 n=$3 ir level
  valgrind --tool=callgrind --instr-atstart=no --collect-atstart=no --callgrind-out-file="$work/$impl.$op.out" \
    "$driver" --impl "$impl" --op "$op" --poses "$n" "${extra[@]}" >"$work/$impl.$op.log" 2>"$work/$impl.$op.err" ||
    { echo "instruction_counts.sh: $impl $op failed:" >&2; cat "$work/$impl.$op.err" >&2; return 1; }
  ir=$(awk '$1 == "totals:" { print $2; exit }' "$work/$impl.$op.out")
  level=$(sed -n 's/.*simd level \([a-z0-9]*\).*/\1/p' "$work/$impl.$op.log")
  echo "$level" >"$work/level"
  echo "$impl,$op,$n,$ir,$(awk -v ir="$ir" -v n="$n" 'BEGIN { printf "%.3f", ir / n }')" >"$work/$impl.$op.row"
}

pairs=()
while read -r impl op; do
  [[ -z $impls || ,$impls, == *,$impl,* ]] && pairs+=("$impl $op")
done < <("$driver" --list)
((${#pairs[@]})) || { echo "instruction_counts.sh: no implementation matches '$impls'" >&2; exit 2; }
running=0 failed=0
for pair in "${pairs[@]}"; do
  read -r impl op <<<"$pair"
  n=$poses
  [[ $impl == numeric ]] && n=$((poses < 256 ? poses : 256))
  count "$impl" "$op" "$n" &
  if ((++running >= 2)); then
    wait -n || failed=1
    running=$((running - 1))
  fi
done
while ((running--)); do wait -n || failed=1; done
((!failed)) || exit 1
{
  echo "# cpu=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n 1)"
  echo "# tool=$(valgrind --version)"
  echo "# simd_level=$(cat "$work/level")"
  echo "implementation,operation,poses,instructions,instructions_per_pose"
  for pair in "${pairs[@]}"; do
    read -r impl op <<<"$pair"
    cat "$work/$impl.$op.row" || { echo "instruction_counts.sh: no count for $impl $op" >&2; exit 1; }
  done
} >"$out"
