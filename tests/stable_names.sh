#!/bin/sh
# tests.names_are_stable: every ctest name is stable and readable.  A
# GoogleTest parameterised test's name dumps its parameter's bytes
# ("# GetParam() = 152-byte object <...>"), pointers included, so that the
# name changes from build to build and `ctest -R`, JUnit history and flaky
# test trackers lose it.
#   stable_names.sh LIST_FILE   (the output of `ctest -N`), or
#   stable_names.sh --build DIR
set -eu
if [ "$1" = --build ]; then
  list=$(ctest --test-dir "$2" -N)
else
  list=$(cat "$1")
fi
names=$(printf '%s\n' "$list" | sed -n 's/^ *Test *#[0-9]*: //p')
count=$(printf '%s\n' "$names" | grep -c . || true)
[ "$count" -gt 0 ] || { echo "FAIL: no tests listed"; exit 1; }
bad=$(printf '%s\n' "$names" | grep -E 'GetParam\(\)|-byte object|[[:space:]]' || true)
if [ -n "$bad" ]; then
  echo "FAIL: test names that are not stable:"
  printf '%s\n' "$bad"
  exit 1
fi
echo "$count test names, all stable"
