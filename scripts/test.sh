#!/usr/bin/env bash
# Installs, builds and runs every test (ctest). With --sanitize, builds into build-asan/ with
# AddressSanitizer and UndefinedBehaviorSanitizer instead.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
args=()
if [ "${1:-}" = "--sanitize" ]; then
  export INSOLED_BUILD_DIR="$root/build-asan"
  args=(-DINSOLED_SANITIZE=ON -DINSOLED_BENCHMARKS=OFF)
fi
"$root/scripts/build.sh" "${args[@]}"
cd "${INSOLED_BUILD_DIR:-$root/build}"
# A failed test runs once more before the run fails: the pty hang-up test has been seen to fail
# once on a heavily loaded machine (a spurious end of stream right after the first open; see the
# issue notes), and a real regression fails both runs.
ctest --output-on-failure -j"$(nproc)" --timeout 600 --repeat until-pass:2
