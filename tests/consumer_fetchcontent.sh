#!/bin/sh
# package.consumer_fetchcontent: examples/consumer with ominus taken through
# FetchContent from this checkout.
#
# package.consumer_installed already builds and runs the whole consumer
# (its checks, its wrong variant, its gate) against the installed package.
# What FetchContent changes is how ominus joins the build, so this test checks
# that and compiles only what is new:
#   - ominus configures as a subproject, with the same ominus:: targets and
#     ominus_add_checks / ominus_add_tool working;
#   - building the consumer would build only the libraries it links: no
#     tool, tests, benchmarks or peers of ominus's, and no test of ominus's
#     registered in the consumer's ctest;
#   - a program that includes ominus's headers compiles with the build
#     tree's include paths and flags.
# Linking and running it would build ominus's libraries once more, from the
# same sources the project's build compiled and the installed consumer ran.
#   consumer_fetchcontent.sh SOURCE_DIR WORK_DIR
set -eu
source=$1 work=$2
rm -rf "$work"
cmake -S "$source/examples/consumer" -B "$work" -G "Unix Makefiles" -DOMINUS_SOURCE_DIR="$source" \
  -DCMAKE_BUILD_TYPE= -DCMAKE_CXX_FLAGS=-O0 > "$work.configure.log" 2>&1 || { cat "$work.configure.log"; exit 1; }

# The targets that `cmake --build` of the whole consumer would build: those
# reachable from `all` in the generated Makefile2, without compiling them.
awk -F': ' '
  NF == 2 && $1 !~ /^#/ { edges[$1] = edges[$1] " " $2 }
  END {
    queue[1] = "all"; seen["all"] = 1; n = 1
    for (i = 1; i <= n; i++) {
      count = split(edges[queue[i]], next_nodes, " ")
      for (j = 1; j <= count; j++) if (!(next_nodes[j] in seen)) { seen[next_nodes[j]] = 1; queue[++n] = next_nodes[j] }
    }
    for (node in seen) if (match(node, /CMakeFiles\/[^\/]+\.dir\/all$/)) {
      name = substr(node, RSTART + 11); sub(/\.dir\/all$/, "", name); print name
    }
  }' "$work/CMakeFiles/Makefile2" | sort > "$work.targets"
for target in relative_pose ypr_checks ypr_wrong_checks ypr_ominus_tool ominus_core ominus_oracle ominus_verify ominus_cli; do
  grep -qx "$target" "$work.targets" || { echo "FAIL: the consumer's build would not build $target"; cat "$work.targets"; exit 1; }
done
for foreign in ominus ominus_catalogue_test ominus_bench ominus_peers; do
  if grep -qx "$foreign" "$work.targets"; then
    echo "FAIL: a consumer's build would build ominus's $foreign"
    exit 1
  fi
done
if ctest --test-dir "$work" -N | grep -q "Catalogue\.\|Rejects\.\|package\.\|gate\.unchanged"; then
  echo "FAIL: ominus's own tests were registered in the consumer's build"
  exit 1
fi

# The program's object alone: its compile line as ominus::ominus gives it.
make -C "$work" relative_pose.o > "$work.build.log" 2>&1 || { cat "$work.build.log"; exit 1; }
grep -q -- "-I$source/include" "$work/CMakeFiles/relative_pose.dir/flags.make" ||
  { echo "FAIL: no include path of ominus on the program's compile line"; exit 1; }
echo "FetchContent: the consumer configures, would build only ominus's libraries, and its program compiles"
