#!/usr/bin/env bash
# Installs what is missing and builds insoled into build/ (or INSOLED_BUILD_DIR; Release with
# debug info, warnings as errors). Extra arguments go to cmake's configure step after ours, so
# they win, e.g. -DINSOLED_SANITIZE=ON or -DINSOLED_WERROR=OFF.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/install-deps.sh"
"$root/scripts/web-build.sh"          # the dashboard into web/dist/
build="${INSOLED_BUILD_DIR:-$root/build}"
# ccache keys on paths relative to the clone, so that another clone of the same sources (CI) reuses
# what this machine compiled before.
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$root}"
# With -g the compiler's working directory is part of the key unless told otherwise: without this,
# a second clone on the same machine compiles everything again (the debug info keeps the first
# clone's folder, which only a debugger reads).
export CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-1}"
cmake -S "$root" -B "$build" -G Ninja -DINSOLED_WERROR=ON "$@" >/dev/null
cmake --build "$build" -j"$(nproc)"
