#!/usr/bin/env bash
# Installs every Debian package insoled needs to build, test and run. Idempotent: quiet and quick
# when everything is already there. Needs root (or sudo) only when something is missing.
set -euo pipefail

packages=(
  cmake ninja-build g++ ccache pkg-config
  libboost-dev libboost-system-dev      # Asio and Beast (Boost 1.74, header-only parts)
  libeigen3-dev                         # the ANN, and the FFT of the ApEn surrogates
  nlohmann-json3-dev                    # configuration, model files, the server's messages
  libsqlite3-dev sqlite3                # storage
  tzdata                                # IANA time zones for daily summaries (read as TZif files)
  e2fsprogs                             # chattr, for the read-only database test
  faketime                              # the host clock stepped under a running daemon (libfaketime)
  libsodium-dev                         # clinicians' logins: Argon2id password hashes, random
                                        # session ids and API tokens, constant-time comparisons
  libcli11-dev                          # the command line: subcommands, --help, usage errors
  libgtest-dev libgmock-dev             # tests
  libbenchmark-dev                      # benchmarks (BENCHMARKS.md)
  nodejs                                # the dashboard's build and tests (the machine's Node.js 20 brings npm)
  chromium                              # the dashboard's browser tests (playwright-core drives it)
  firefox-esr                           # the same in Firefox (puppeteer-core over WebDriver BiDi;
                                        # playwright-core cannot drive a stock Firefox)
  zlib1g-dev                            # gzip of the dashboard's files (server/http/static_files)
  wrk                                   # the HTTP server's load benchmark (BENCHMARKS.md)
  libssl-dev openssl                    # HTTPS and WSS (server/http/tls_context); the tests make
                                        # their own certificate with the openssl command
  clang libclang-rt-14-dev              # libFuzzer targets (tests/fuzz, scripts/fuzz.sh)
  postgresql libpq-dev                  # the clinic hub's database (docs/hub.md): libpq to build,
                                        # the server for the tests, which start their own
)

missing=()
for p in "${packages[@]}"; do
  if [ "$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null)" != "install ok installed" ]; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
