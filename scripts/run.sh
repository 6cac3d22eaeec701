#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs insoled. Until the daemon (`insoled run`)
# lands, this runs the signal pipeline on a real recording and prints its factors.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/build.sh"
exec "$root/build/server/insoled" factors "$root/../shared/data/real/gaitpdb-ga/GaCo01_01.csv" "$@"
