#!/usr/bin/env bash
# depthcue's main job end to end: set-up and build, then analyse the bundled example results
# (the seed study's rotating-cylinder experiment) and print the ANOVA table.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
scripts/setup.sh
"${DEPTHCUE_BUILD_DIR:-build/release}/depthcue" analyze examples/results/rotating_cylinder.csv \
  --dv percent_correct --factor display --test all
