#!/usr/bin/env bash
# The whole test suite: set-up and build, the formatting check, then every ctest tier.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
scripts/setup.sh
scripts/check-format.sh
ctest --test-dir "${DEPTHCUE_BUILD_DIR:-build/release}" --output-on-failure --parallel "$(nproc)"
