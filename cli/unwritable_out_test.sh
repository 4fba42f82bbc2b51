#!/bin/sh
# *.unwritable_out_exits_2: a subcommand whose output directory cannot be
# created exits 2 and names the path.  The directory lies under a regular
# file, which no user, root included, can create.
#   unwritable_out_test.sh WORK_DIR OMINUS SUBCOMMAND ARGS...
set -eu
work=$1
shift
rm -rf "$work" && mkdir -p "$work" && : >"$work/afile"
out=$work/afile/sub
status=0
"$@" --out "$out" 2>"$work/stderr" || status=$?
cat "$work/stderr"
[ "$status" = 2 ] || { echo "FAIL: exit $status, not 2"; exit 1; }
grep -qF "$out" "$work/stderr" || { echo "FAIL: the message does not name $out"; exit 1; }
echo "exit 2, naming $out"
