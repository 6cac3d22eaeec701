#!/usr/bin/env bash
# The suite's sanitizer and fuzzing part (RELIABILITY.md), as CI runs it after the ordinary tests:
# one clang build in build-fuzz/ with every library under AddressSanitizer, UndefinedBehavior-
# Sanitizer and libFuzzer's coverage (INSOLED_FUZZ=ON), then
#   1. the test programs of what reads input, keeps the record and serves it (the wire and
#      recording parsers, the episode builder and time zones, the configuration and model files,
#      the records' JSON, the store and its writer thread; with INSOLED_SANITIZE_SERVER=1 also the
#      HTTP server and the WebSocket stream, `insoled run` as a process, instrumented, and the
#      clinic hub on a real PostgreSQL) under the sanitizers: any report fails;
#   2. every fuzz target (tests/fuzz/README.md: the quick ones and the HTTP server's, the one
#      with Beast's code) for SECONDS (default 15).
# Not in it, to fit CI's budget on two cores: the numeric core (classify, sim, signal, insole),
# the link's and the uplink's and the CLI's test programs, and the server's unless asked for.
# RELIABILITY.md says how to run them all: scripts/test.sh --sanitize.
#
#   scripts/sanitized-checks.sh [SECONDS]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
seconds="${1:-15}"
"$root/scripts/install-deps.sh"
build="${INSOLED_FUZZ_BUILD_DIR:-$root/build-fuzz}"
export INSOLED_FUZZ_BUILD_DIR="$build"
source "$root/scripts/fuzz-configure.sh"
programs=(core_base_tests core_wire_tests core_recording_tests core_daily_tests config_tests records_tests db_tests)
targets=("${quick_fuzz_targets[@]}" "${server_fuzz_targets[@]}")
extra=()
# INSOLED_SANITIZE_SERVER=1: also the server's, the daemon's and the hub's programs (not in CI: their
# Beast-heavy test sources are more compile on top of the `http` target's, RELIABILITY.md).
if [ "${INSOLED_SANITIZE_SERVER:-0}" = 1 ]; then
  programs+=(http_tests daemon_tests hub_tests)
  extra=(insoled)
  export INSOLED_SOAK_HOURS="${INSOLED_SOAK_HOURS:-2}"  # the soak (hub_tests) replays 2 h under ASan, not 24
fi
# One build of all, so that the two cores stay busy to the end.
cmake --build "$build" --target "${programs[@]}" "${extra[@]}" "${targets[@]/#/fuzz_}" -j2
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
failed=()
for p in "${programs[@]}"; do
  exe="$(find "$build/tests" -type f -name "$p" -perm -u+x | head -1)"
  start=$(date +%s)
  if (cd "$(dirname "$exe")" && "$exe" --gtest_brief=1 >"$build/$p.log" 2>&1); then
    echo "sanitized $p: passed in $(($(date +%s) - start)) s"
  else
    echo "sanitized $p: FAILED (log: $build/$p.log)"
    tail -60 "$build/$p.log" >&2
    failed+=("$p")
  fi
done
INSOLED_FUZZ_NO_BUILD=1 "$root/scripts/fuzz.sh" all "$seconds" || failed+=(fuzzing)
if [ ${#failed[@]} -gt 0 ]; then
  echo "sanitized checks failed: ${failed[*]}" >&2
  exit 1
fi
