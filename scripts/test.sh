#!/usr/bin/env bash
# Installs, builds and runs every test (ctest), then the sanitizer and fuzzing checks
# (scripts/sanitized-checks.sh: the parsers' and the store's tests under ASan + UBSan, and a short
# run of each quick fuzz target, INSOLED_FUZZ_SECONDS per target, default 10). With --sanitize,
# builds the whole suite into build-asan/ with AddressSanitizer and UndefinedBehaviorSanitizer
# instead, and runs it.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
args=()
sanitize=no
if [ "${1:-}" = "--sanitize" ]; then
  sanitize=yes
  export INSOLED_BUILD_DIR="$root/build-asan"
  args=(-DINSOLED_SANITIZE=ON -DINSOLED_BENCHMARKS=OFF)
fi
"$root/scripts/build.sh" "${args[@]}"
(cd "${INSOLED_BUILD_DIR:-$root/build}" && ctest --output-on-failure -j"$(nproc)" --timeout 600)
if [ "$sanitize" = no ]; then
  "$root/scripts/sanitized-checks.sh" "${INSOLED_FUZZ_SECONDS:-10}"
  # By hand, not in CI (its 30 minutes): INSOLED_SANITIZE_SERVER=1 scripts/sanitized-checks.sh,
  # scripts/tsan-checks.sh (RELIABILITY.md).
fi
