#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs the daemon, `insoled run` (with no
# configuration: the built-in simulated day, the default model, episodes in ./insoled.db, the
# dashboard and REST API on http://127.0.0.1:8080/) until Ctrl-C. Extra arguments go to
# `insoled run`, e.g. --config FILE or --set key=value. Once the link is up, the dashboard's URL
# and, on the first start, the admin's password are repeated on the last lines.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/build.sh"
log="$(mktemp)"
# A first start with no arguments: fill the new database with four weeks of simulated days in the
# background (scripts/demo-history.sh, through the real pipeline), so that the dashboard's history
# has something to show while today's record grows live.
history_pid=""
if [ $# -eq 0 ] && [ ! -e insoled.db ]; then
  setsid nice -n 10 "$root/scripts/demo-history.sh" 28 > insoled-demo-history.log 2>&1 &
  history_pid=$!
fi
# The dashboard is served from its build output (scripts/web-build.sh, run by build.sh).
"$root/build/server/insoled" run --set http.web_root="$root/web/dist" "$@" 2> >(tee "$log" >&2) &
pid=$!
trap 'kill -INT "$pid" 2>/dev/null || true; [ -z "$history_pid" ] || kill -- "-$history_pid" 2>/dev/null || true' INT TERM
for _ in $(seq 300); do
  grep -q "link: up" "$log" && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.1
done
url="$(grep -o 'dashboard at [^ ]*' "$log" | tail -n 1 | cut -d' ' -f3 || true)"
password="$(grep -o 'log in as admin with password [^ ]*' "$log" | tail -n 1 | awk '{print $NF}' || true)"
if [ -n "$url" ]; then
  echo "insoled: the dashboard is at $url" >&2
  if [ -n "$password" ]; then
    echo "insoled: log in as admin with password $password (shown on the first start only)" >&2
  else
    echo "insoled: log in with your user (insoled user add NAME --role admin makes one)" >&2
  fi
  if [ -n "$history_pid" ]; then
    echo "insoled: the last 28 days of a simulated wearer are being imported in the background (a few minutes; insoled-demo-history.log)" >&2
  fi
fi
status=0
wait "$pid" || status=$?
[ -z "$history_pid" ] || kill -- "-$history_pid" 2>/dev/null || true
rm -f "$log"
exit "$status"
