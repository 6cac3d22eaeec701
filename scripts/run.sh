#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs the daemon, `insoled run` (with no
# configuration: the built-in simulated day, the default model, episodes in ./insoled.db) until
# Ctrl-C. Extra arguments go to `insoled run`, e.g. --config FILE or --set key=value.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/build.sh"
# The dashboard is served from its build output (scripts/web-build.sh, run by build.sh).
exec "$root/build/server/insoled" run --set "http.web_root=$root/web/dist" "$@"
