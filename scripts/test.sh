#!/usr/bin/env bash
# The README's test command, and CI's (.ci/run): installs, builds and passes every test.
#   1. the ordinary build (build/, what scripts/run.sh runs and the benchmarks measure) and the
#      whole suite, ctest;
#   2. scripts/sanitized-checks.sh: the parsers' and the store's tests under ASan + UBSan (clang,
#      build-fuzz/) and a short run of every fuzz target, INSOLED_FUZZ_SECONDS per target
#      (default 10);
#   3. scripts/tsan-checks.sh: the threaded parts under ThreadSanitizer (clang, build-tsan/).
# With --sanitize, instead: the whole suite built with gcc under ASan + UBSan, warnings as errors,
# into build-asan/, and run there (a sanitizer report in any test, or in any daemon a test
# starts, fails it). Not in CI: a build of the whole suite a second time does not fit CI's 30
# minutes beside the rest (RELIABILITY.md, "Sanitizers").
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
step() { echo "== $(date -u +%H:%M:%S) $*"; }
if [ "${1:-}" = "--sanitize" ]; then
  # -O1 with little debug info (-g1: functions and lines, what a sanitizer's stack needs): the
  # sanitizers' own advice, and much less compile time than -O2 -g.
  INSOLED_BUILD_DIR="$root/build-asan" "$root/scripts/build.sh" -DINSOLED_SANITIZE=ON \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG"
  # The daemons, hubs and command-line runs the tests start inherit these. verify_asan_link_order=0:
  # the clock test preloads libfaketime ahead of gcc's shared ASan runtime.
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1:verify_asan_link_order=0"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  export INSOLED_SOAK_HOURS="${INSOLED_SOAK_HOURS:-2}"  # the soak replays 2 h under ASan, not 24
  cd "$root/build-asan" && exec ctest --output-on-failure -j"$(nproc)" --timeout 600
fi
start_s=$(date +%s)
step "1/3 the ordinary build and the whole suite (build/)"
"$root/scripts/build.sh"
(cd "${INSOLED_BUILD_DIR:-$root/build}" && ctest --output-on-failure -j"$(nproc)" --timeout 600)
step "2/3 the parsers' and the store's tests under ASan + UBSan, every fuzz target (build-fuzz/)"
"$root/scripts/sanitized-checks.sh" "${INSOLED_FUZZ_SECONDS:-10}"
step "3/3 the threaded parts under ThreadSanitizer (build-tsan/)"
"$root/scripts/tsan-checks.sh"
step "all passed in $(($(date +%s) - start_s)) s"
