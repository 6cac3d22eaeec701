#!/usr/bin/env bash
# Builds one libFuzzer target of tests/fuzz with clang into build-fuzz/ and runs it for SECONDS at
# nice 10 (tests/fuzz/README.md). Exits non-zero when the fuzzer finds a crash, a leak or a
# sanitizer report; the input is then in build-fuzz/fuzz-artifacts/TARGET/.
#
#   scripts/fuzz.sh TARGET SECONDS [extra libFuzzer flags...]     e.g. scripts/fuzz.sh http 600
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
if [ $# -lt 2 ]; then
  echo "usage: scripts/fuzz.sh TARGET SECONDS [libFuzzer flags...]" >&2
  exit 2
fi
target="$1"
seconds="$2"
shift 2
"$root/scripts/install-deps.sh"
build="${INSOLED_FUZZ_BUILD_DIR:-$root/build-fuzz}"
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$root}"
if [ ! -f "$build/CMakeCache.txt" ]; then
  CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DINSOLED_FUZZ=ON -DBUILD_TESTING=OFF \
    -DINSOLED_BENCHMARKS=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
fi
cmake --build "$build" --target "fuzz_$target" -j2
seeds="$root/tests/fuzz/corpus/$target"
corpus="$build/fuzz-corpus/$target"
artifacts="$build/fuzz-artifacts/$target"
mkdir -p "$corpus" "$artifacts"
# The corpus it grows comes first (new inputs go there); the seeds are read only.
nice -n 10 "$build/tests/fuzz/fuzz_$target" -max_total_time="$seconds" -print_final_stats=1 \
  -artifact_prefix="$artifacts/" -timeout=10 -rss_limit_mb=2048 "$@" "$corpus" "$seeds"
