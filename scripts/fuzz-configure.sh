# Sourced by scripts/fuzz.sh and scripts/sanitized-checks.sh: the quick fuzz targets (those
# without Beast, which build in minutes), and the configuration of the clang build with libFuzzer
# coverage, ASan and UBSan on every library (INSOLED_FUZZ=ON) in "$build", once.
# -O1 with line tables only: what the sanitizers' own documentation advises (readable stacks, a
# third less compile time than -O2 -g, which CI's budget needs). BUILD_TESTING is on so that the
# same build can make the test programs that sanitized-checks.sh runs; nothing is built here.
quick_fuzz_targets=(frames recording config model tzif raw_minute records)
server_fuzz_targets=(http)  # with Beast's code (the HTTP server): a longer build, in CI all the same
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$root}" CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-1}"
if [ ! -f "$build/CMakeCache.txt" ]; then
  CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DINSOLED_FUZZ=ON -DBUILD_TESTING=ON \
    -DINSOLED_BENCHMARKS=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG" >/dev/null
fi
