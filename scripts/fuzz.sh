#!/usr/bin/env bash
# Builds libFuzzer targets of tests/fuzz with clang into build-fuzz/ and runs each for SECONDS at
# nice 10 (tests/fuzz/README.md). TARGET is one name, `quick` (the targets without Beast, which
# build in minutes) or `all`. Exits non-zero when a fuzzer finds a crash, a leak, a sanitizer
# report or a broken property; the input is then in build-fuzz/fuzz-artifacts/TARGET/. A line per
# target with its figures (executions, coverage, corpus) goes to build-fuzz/fuzz-summary.txt.
#
#   scripts/fuzz.sh TARGET SECONDS [extra libFuzzer flags...]     e.g. scripts/fuzz.sh http 600
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
if [ $# -lt 2 ]; then
  echo "usage: scripts/fuzz.sh TARGET|quick|all SECONDS [libFuzzer flags...]" >&2
  exit 2
fi
which="$1"
seconds="$2"
shift 2
build="${INSOLED_FUZZ_BUILD_DIR:-$root/build-fuzz}"
# INSOLED_FUZZ_NO_BUILD=1: run what is built (several runs at once must not share one ninja;
# sanitized-checks.sh builds the targets with its test programs in one go).
building=yes
[ "${INSOLED_FUZZ_NO_BUILD:-0}" = 1 ] && building=no
[ "$building" = yes ] && "$root/scripts/install-deps.sh"
source "$root/scripts/fuzz-configure.sh"
case "$which" in
  quick) targets=("${quick_fuzz_targets[@]}") ;;
  all) targets=("${quick_fuzz_targets[@]}" "${server_fuzz_targets[@]}") ;;
  *) targets=("$which") ;;
esac
[ "$building" = yes ] && cmake --build "$build" --target "${targets[@]/#/fuzz_}" -j2
status=0
for target in "${targets[@]}"; do
  seeds="$root/tests/fuzz/corpus/$target"
  corpus="$build/fuzz-corpus/$target"
  artifacts="$build/fuzz-artifacts/$target"
  log="$build/fuzz-$target.log"
  mkdir -p "$corpus" "$artifacts"
  # The corpus it grows comes first (new inputs go there); the seeds are read only. Inputs are
  # capped at 64 KiB so that large seeds do not slow every mutation.
  if nice -n 10 "$build/tests/fuzz/fuzz_$target" -max_total_time="$seconds" -print_final_stats=1 \
    -artifact_prefix="$artifacts/" -timeout=10 -rss_limit_mb=2048 -max_len=65536 "$@" "$corpus" "$seeds" \
    >"$log" 2>&1; then
    result=ok
  else
    result=FOUND
    status=1
    tail -40 "$log" >&2
  fi
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || echo '?')
  feat=$(grep -o 'ft: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || echo '?')
  files=$(find "$corpus" -type f | wc -l)
  line="$(date -u +%FT%TZ) $target ${seconds}s: $result, $runs inputs, cov $cov, ft $feat, corpus $files files"
  echo "$line" | tee -a "$build/fuzz-summary.txt"
done
exit $status
