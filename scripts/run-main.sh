#!/usr/bin/env bash
# depthcue's main job end to end: set-up and build, then the demo — the demo protocol run
# headless for four model subjects on the light field display and on a 2D monitor, one CSV
# per session under out/demo/, then the per-condition summary, the ANOVA table and a
# psychometric fit.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
scripts/setup.sh
"${DEPTHCUE_BUILD_DIR:-build/release}/depthcue" demo --out out/demo
