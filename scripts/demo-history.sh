#!/usr/bin/env bash
# Fills the daemon's database with DAYS past days of simulated wear (default 28), through the real
# pipeline: `insoled simulate day` writes each day's recording, `insoled import` classifies it and
# stores its episodes and daily summary, as `insoled run` would have live. For demos: the
# dashboard's history then has weeks to show. Arguments after DAYS go to `insoled import` (the same
# --config/--set as the daemon's, so that the database and wearer.time_zone agree).
#
# Each day starts at 07:00 local time, lasts 11-15 h (every seventh day 6 h, so some days are
# not valid: too little wear time), with its own seed. A day already stored is refused by import
# and skipped. About 10 s of CPU per day on the reference machine; run it niced in the background.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
insoled="${INSOLED_BIN:-$root/build/server/insoled}"
days="${1:-28}"
shift || true
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
stored=0
for k in $(seq "$days" -1 1); do
  date_k="$(date -d "today - $k days" +%F)"
  hours=$((11 + (k * 3) % 5))
  [ $((k % 7)) -eq 3 ] && hours=6
  "$insoled" simulate day --hours "$hours" --seed $((1000 + k)) --out "$tmp/day.csv" >/dev/null
  # Without an offset --start is local time in wearer.time_zone.
  if "$insoled" import "$tmp/day.csv" --start "${date_k}T07:00:00" "$@"; then
    stored=$((stored + 1))
  fi
  rm -f "$tmp/day.csv"
done
echo "demo-history: $stored of $days days stored"
