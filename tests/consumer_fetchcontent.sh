#!/bin/sh
# package.consumer_fetchcontent: examples/consumer with ominus taken through
# FetchContent from this checkout (not top-level: no tests, benchmarks, peers
# or tool of ominus's are built, only the libraries the consumer links).
#   consumer_fetchcontent.sh SOURCE_DIR WORK_DIR
set -eu
source=$1 work=$2
rm -rf "$work"
# -O0: ominus is compiled again here, the longest step of the release tests;
# -O0 builds it 13 % faster than -O1 (85 s vs 98 s on 2 cores), and the
# consumer's tests still take 6 s.
cmake -S "$source/examples/consumer" -B "$work" -DOMINUS_SOURCE_DIR="$source" -DCMAKE_BUILD_TYPE= -DCMAKE_CXX_FLAGS=-O0 \
  > "$work.configure.log"
cmake --build "$work" -j "${CMAKE_BUILD_PARALLEL_LEVEL:-2}" > "$work.build.log" 2>&1 || { cat "$work.build.log"; exit 1; }
ctest --test-dir "$work" --output-on-failure -j 2 > "$work.ctest.log" 2>&1 || { cat "$work.ctest.log"; exit 1; }
tail -n 3 "$work.ctest.log"
for built in cli/ominus verify/ominus_catalogue_test bench/ominus_bench; do
  if [ -e "$work/_deps/ominus-build/$built" ]; then
    echo "FAIL: ominus built $built inside a consumer's build"
    exit 1
  fi
done
if ctest --test-dir "$work" -N | grep -q "Catalogue\.\|Rejects\."; then
  echo "FAIL: ominus's own tests were registered in the consumer's build"
  exit 1
fi
echo "FetchContent: only the libraries were built; the consumer's tests pass"
