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
ctest --output-on-failure -j"$(nproc)" --timeout 600
