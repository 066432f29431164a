#!/usr/bin/env bash
# Fails when any tracked C++ file differs from what .clang-format asks for.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
mapfile -t files < <(git ls-files -- '*.cpp' '*.hpp' '*.h')
if [ ${#files[@]} -eq 0 ]; then
  exit 0
fi
# Pinned: another clang-format version formats some constructs differently, so CI and every
# developer run the one Debian 12 ships (packages.txt).
formatter=clang-format-14
if ! command -v "$formatter" >/dev/null; then
  echo "check-format: $formatter not found (scripts/setup.sh installs it)" >&2
  exit 1
fi
if ! "$formatter" --dry-run -Werror "${files[@]}"; then
  echo "check-format: run '$formatter -i' on the files above" >&2
  exit 1
fi
echo "check-format: ${#files[@]} files formatted"
