#!/usr/bin/env bash
# The whole test suite: set-up and build, the formatting check, then every ctest tier. The
# [gui] tier needs an X display: without one, ctest runs on a virtual Xvfb screen of
# 1280 x 1024 at 24 bits (big enough for a light field framelet and the pilot view).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
scripts/setup.sh
scripts/check-format.sh
build_dir=${DEPTHCUE_BUILD_DIR:-build/release}
# Qt wants a private runtime folder; give it one rather than let it warn on every test.
if [ -z "${XDG_RUNTIME_DIR:-}" ]; then
  export XDG_RUNTIME_DIR="$root/$build_dir/xdg-runtime"
  mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
fi
run_ctest=(ctest --test-dir "$build_dir" --output-on-failure --parallel "$(nproc)")
if [ -n "${DISPLAY:-}" ]; then
  "${run_ctest[@]}"
else
  xvfb-run --auto-servernum --server-args="-screen 0 1280x1024x24 -nolisten tcp" "${run_ctest[@]}"
fi
