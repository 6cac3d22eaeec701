#!/usr/bin/env bash
# The threaded parts under ThreadSanitizer (RELIABILITY.md), as CI runs it last in scripts/test.sh:
# one clang build in build-tsan/ with every library and program instrumented (INSOLED_TSAN=ON),
# then the test programs of the parts that run threads:
#   link_tests    the link's strand, its supervisor and sources, the status board's readers
#   db_tests      the storage thread (episode_writer) beside its submitters and the readers
#   http_tests    the HTTP server's I/O threads, the password workers, the WebSocket fan-out
#   uplink_tests  the uplink's sender thread against a real hub (PostgreSQL)
#   daemon_tests  `insoled run` itself, instrumented, as a process: every thread at once
# Any report fails (halt_on_error; a report inside a child daemon makes it exit 66, which its test
# sees as a failure).
#
#   scripts/tsan-checks.sh
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/install-deps.sh"
build="${INSOLED_TSAN_BUILD_DIR:-$root/build-tsan}"
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$root}" CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-1}"
if [ ! -f "$build/CMakeCache.txt" ]; then
  CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DINSOLED_TSAN=ON -DINSOLED_WERROR=ON -DBUILD_TESTING=ON \
    -DINSOLED_BENCHMARKS=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG" >/dev/null
fi
programs=(link_tests db_tests http_tests uplink_tests daemon_tests)
cmake --build "$build" --target "${programs[@]}" insoled -j2
export TSAN_OPTIONS="halt_on_error=1:exitcode=66:second_deadlock_stack=1:suppressions=$root/tests/tsan-suppressions.txt"
failed=()
# Each program as two gtest shards side by side, one per core: the daemon's tests mostly wait on
# the processes they start (161 s in one shard on the 2-core machine), and the tests are written to
# run beside each other (ctest -j2 runs them so in build/).
shards=2
for p in "${programs[@]}"; do
  exe="$(find "$build/tests" -type f -name "$p" -perm -u+x | head -1)"
  start=$(date +%s)
  pids=()
  for ((k = 0; k < shards; k++)); do
    (cd "$(dirname "$exe")" && GTEST_TOTAL_SHARDS=$shards GTEST_SHARD_INDEX=$k "$exe" --gtest_brief=1 \
      >"$build/$p.$k.log" 2>&1) &
    pids+=($!)
  done
  bad=()
  for ((k = 0; k < shards; k++)); do
    wait "${pids[$k]}" || bad+=("$k")
  done
  if [ ${#bad[@]} -eq 0 ]; then
    echo "tsan $p: passed in $(($(date +%s) - start)) s ($shards shards)"
  else
    for k in "${bad[@]}"; do
      log="$build/$p.$k.log"
      echo "tsan $p: FAILED (shard $k of $shards, log: $log)"
      grep -n -A40 "WARNING: ThreadSanitizer" "$log" | head -120 >&2 || tail -60 "$log" >&2
    done
    failed+=("$p")
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "thread sanitizer checks failed: ${failed[*]}" >&2
  exit 1
fi
