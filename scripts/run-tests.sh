#!/usr/bin/env bash
# The whole test suite, in two tiers over every ctest label (cpu, gl, gui), and a third:
#   1. Release (-O3, -Werror), as users build it: set-up and build, the formatting check, the
#      tests;
#   2. Debug with AddressSanitizer and UndefinedBehaviorSanitizer (DEPTHCUE_SANITIZE), so the
#      asserts run and any memory error or undefined behaviour fails the run;
#   3. where Clang is installed (Debian's clang-14 brings libFuzzer), the fuzz harnesses of
#      tests/fuzz: each reader's seed corpus replayed, then DEPTHCUE_FUZZ_SECONDS (15) of
#      mutation per reader under ASan + UBSan. Without Clang the tier says so and is skipped.
# The [gui] tier needs an X display: without one, ctest runs on a virtual Xvfb screen of
# 1280 x 1024 at 24 bits (big enough for a light field framelet and the pilot view).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
scripts/setup.sh
scripts/check-format.sh

# Runs every test of one build folder, on a virtual screen when there is no display.
run_ctest() {
  local build_dir=$1
  # Qt wants a private runtime folder; give it one rather than let it warn on every test.
  if [ -z "${XDG_RUNTIME_DIR:-}" ]; then
    export XDG_RUNTIME_DIR="$root/$build_dir/xdg-runtime"
    mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
  fi
  local ctest_cmd=(ctest --test-dir "$build_dir" --output-on-failure --parallel "$(nproc)")
  if [ -n "${DISPLAY:-}" ]; then
    "${ctest_cmd[@]}"
  else
    xvfb-run --auto-servernum --server-args="-screen 0 1280x1024x24 -nolisten tcp" \
      "${ctest_cmd[@]}"
  fi
}

echo "run-tests: tier 1 of 2: Release"
run_ctest "${DEPTHCUE_BUILD_DIR:-build/release}"

echo "run-tests: tier 2 of 2: Debug with AddressSanitizer and UndefinedBehaviorSanitizer"
sanitize_dir=${DEPTHCUE_SANITIZE_BUILD_DIR:-build/sanitize}
# -O1 keeps the sanitized tests within CI's time; Debug keeps the asserts (no NDEBUG).
cmake -S . -B "$sanitize_dir" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DDEPTHCUE_SANITIZE=ON \
  -DCMAKE_CXX_FLAGS_DEBUG="-g -O1"
cmake --build "$sanitize_dir" --parallel "$(nproc)"
# Every AddressSanitizer report and any undefined behaviour is fatal. Leak checking is off:
# Mesa's GL driver is unloaded at eglTerminate and leaves allocations that LeakSanitizer can
# only attribute to an unknown module, so no suppression could tell them from ours.
export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
run_ctest "$sanitize_dir"

fuzz_dir=${DEPTHCUE_FUZZ_BUILD_DIR:-build/fuzz}
if command -v clang++ >/dev/null 2>&1; then
  echo "run-tests: tier 3: fuzz harnesses (Clang, libFuzzer, ASan + UBSan)"
  cmake -S . -B "$fuzz_dir" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_COMPILER=clang++ \
    -DDEPTHCUE_FUZZ=ON -DDEPTHCUE_BUILD_TESTS=OFF -DDEPTHCUE_BUILD_GUI=OFF \
    -DCMAKE_CXX_FLAGS_DEBUG="-g -O1"
  cmake --build "$fuzz_dir" --target depthcue_fuzz --parallel "$(nproc)"
  ctest --test-dir "$fuzz_dir" -L fuzz --output-on-failure --parallel "$(nproc)"
else
  echo "run-tests: tier 3 (fuzz harnesses) skipped: no clang++ (install clang-14 to run it)"
fi
