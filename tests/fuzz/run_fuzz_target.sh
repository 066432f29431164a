#!/usr/bin/env bash
# One fuzz test: run_fuzz_target.sh TARGET WORKDIR SECONDS SEED_DIR...
# Replays every seed, then mutates for SECONDS; libFuzzer's exit status is the test's. The
# scratch corpus starts empty each run, so a run is the seeds plus that run's own findings.
set -euo pipefail
target=$1 work=$2 seconds=$3
shift 3
rm -rf "$work" && mkdir -p "$work/corpus"
cd "$work"
seeds=()
for dir in "$@"; do
  [ -d "$dir" ] && seeds+=("$dir")
done
# -rss_limit_mb: a reader must refuse a hostile size before allocating (2 GB is far above
# any real input's need); -timeout: one input may take 10 s at most; the seed corpus is
# replayed whole before any mutation. The same seed each run: a failure reproduces.
exec "$target" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 -seed=1 \
  -print_final_stats=1 corpus "${seeds[@]}"
