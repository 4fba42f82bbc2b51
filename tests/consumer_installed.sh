#!/bin/sh
# package.consumer_installed: what docs/using.md
# tells a user to do, against an install of this build into a temporary
# prefix.  Installs, builds examples/consumer with find_package(ominus), runs
# its tests (its implementation passes every property, its wrong variant
# fails with a counterexample, its gate passes against its own baseline and
# writes JUnit), checks that a program linking only ominus::ominus has no
# Boost, quadmath, CLI11, GoogleTest, RapidCheck or SLEEF on its compile or
# link line, and builds the same program with pkg-config.
#   consumer_installed.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -eu
build=$1 source=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" > "$work/install.log"
cmake -S "$source/examples/consumer" -B "$work/build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
cmake --build "$work/build" -j "${CMAKE_BUILD_PARALLEL_LEVEL:-2}" > "$work/build.log" 2>&1 || { cat "$work/build.log"; exit 1; }
ctest --test-dir "$work/build" --output-on-failure -j 2 > "$work/ctest.log" 2>&1 || { cat "$work/ctest.log"; exit 1; }
tail -n 3 "$work/ctest.log"
grep -q "ypr_checks.inverse_matches_oracle__consumer_ypr_degrees .*Passed" "$work/ctest.log" ||
  { echo "FAIL: the consumer's checks did not run"; exit 1; }

# The wrong variant failed with a shrunk counterexample.
"$work/build/ypr_wrong_checks" > "$work/wrong.log" 2>&1 && { echo "FAIL: the wrong variant passed"; exit 1; }
grep -q "Falsifiable after" "$work/wrong.log" && grep -q 'RC_PARAMS="reproduce=' "$work/wrong.log" ||
  { echo "FAIL: no counterexample or reproduce string for the wrong variant"; cat "$work/wrong.log"; exit 1; }
grep -m 1 -A 1 "FAILED  \]" "$work/wrong.log" || true

# docs/using.md's two gate commands: record a baseline, then gate against it with JUnit.
(cd "$work" && RC_PARAMS=max_success=30 build/ypr_ominus_tool gate --impl consumer_ypr_degrees --baseline ominus-baseline \
   --samples 500 --no-mutation --out gate-record --update-baseline > gate-record.log 2>&1) ||
  { echo "FAIL: recording the consumer's baseline"; cat "$work/gate-record.log"; exit 1; }
(cd "$work" && RC_PARAMS=max_success=30 build/ypr_ominus_tool gate --impl consumer_ypr_degrees --baseline ominus-baseline \
   --samples 500 --no-mutation --out gate-check --junit gate.xml > gate-check.log 2>&1) ||
  { echo "FAIL: the consumer's gate against its own baseline"; cat "$work/gate-check.log"; exit 1; }
xmllint --noout --schema "$source/cli/junit.xsd" "$work/gate.xml"
grep -q 'name="inverse_matches_oracle__consumer_ypr_degrees (fixed seed)"' "$work/gate.xml" ||
  { echo "FAIL: gate.xml lacks the consumer's property"; exit 1; }

# The link interface of ominus::ominus: Eigen only.
flags=$work/build/CMakeFiles/relative_pose.dir/flags.make
link=$work/build/CMakeFiles/relative_pose.dir/link.txt
if grep -Eiq "boost|quadmath|cli11|gtest|gmock|rapidcheck|sleef" "$flags" "$link"; then
  echo "FAIL: a private dependency of ominus::ominus is on the consumer's line:"
  grep -Eih "boost|quadmath|cli11|gtest|gmock|rapidcheck|sleef" "$flags" "$link"
  exit 1
fi
echo "relative_pose links: $(cat "$link")"

# pkg-config, for the plain library.
export PKG_CONFIG_PATH=$prefix/lib/pkgconfig
pc=$(pkg-config --cflags --libs ominus)
echo "pkg-config ominus: $pc"
# shellcheck disable=SC2086
c++ "$source/examples/consumer/relative_pose.cpp" $pc -Wl,-rpath,"$prefix/lib" -o "$work/relative_pose_pc"
"$work/relative_pose_pc" | grep -q "agrees with one at a time: true"
echo "the installed package works for a consumer"
