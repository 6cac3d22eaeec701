#!/usr/bin/env bash
# Builds the dashboard: `npm ci` in web/ when its node_modules is missing or older than the
# lock file, then esbuild into web/dist/ (what the daemon serves: http.web_root). Runs on every
# build: it takes about a second.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root/web"
if [ ! -f node_modules/.package-lock.json ] || [ package-lock.json -nt node_modules/.package-lock.json ]; then
  echo "web-build: npm ci" >&2
  npm ci --no-audit --no-fund --loglevel=error
fi
node build.mjs --out "$root/web/dist" >/dev/null
