#!/usr/bin/env bash
# Formats every C++ file of the tree with .clang-format (clang-format from Debian).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
git ls-files '*.cpp' '*.hpp' | xargs clang-format -i
