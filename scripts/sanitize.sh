#!/usr/bin/env bash
# The sanitizer stage of scripts/test.sh (issue 17): the suite built in build-asan with ASan and
# UBSan (float-cast-overflow included), libtorch on, and every ctest test run except the short list
# below, stopping at the first report. The selection and its time are in docs/BENCHMARKS.md
# ("Sanitizer stage"). Usage: scripts/sanitize.sh [BUILD_DIR]
#   MEO_ASAN_COMBINATIONS_EVERY  engine_combinations_test runs every Nth case (default 11)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
build=${1:-build-asan}
jobs=$(nproc)
start=$(date +%s)

preload="$(gcc -print-file-name=libasan.so):$(gcc -print-file-name=libubsan.so)"
san="-fsanitize=address,undefined -fsanitize=float-cast-overflow -fno-omit-frame-pointer -fno-sanitize-recover=all"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_FLAGS="$san" -DCMAKE_CXX_FLAGS="$san" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" -DMEO_TEST_PRELOAD="$preload" -DMEO_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j"$jobs"
built=$(date +%s)

export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=0:detect_stack_use_after_return=0"
export LSAN_OPTIONS="suppressions=$root/scripts/sanitize.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export MEO_COMBINATIONS_EVERY=${MEO_ASAN_COMBINATIONS_EVERY:-11}

# Not run under the sanitizers (everything else is, new tests included):
#   install_consumer  installs the build and compiles a consumer against it: packaging, not memory
#                     (the consumer would need the sanitizer flags too); the plain build runs it.
#   label "host"      tests that load libmeo into a real host program (Blender, Mono, Chromium through
#                     the CLI's server): the host is not instrumented; the plain build runs them.
#   readme_commands   the README's commands as a user types them (the demo, a server, Python, the
#                     add-on zip): documentation, each command's memory covered by the tests above.
excluded='install_consumer|readme_commands'
# The Python tests (an uninstrumented interpreter loading the instrumented libmeo.so through
# ctypes) get the runtimes through LD_PRELOAD, without leak checking (MEO_TEST_PRELOAD in
# tests/CMakeLists.txt says why).
(cd "$build" && ctest --output-on-failure -j"$jobs" -E "^($excluded)\$" -LE '^host$')
done_at=$(date +%s)
echo "sanitizer stage: build $((built - start)) s, tests $((done_at - built)) s"
