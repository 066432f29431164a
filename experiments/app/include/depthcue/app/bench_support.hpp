#pragma once

#include "depthcue/app/args.hpp"

#include <chrono>
#include <string>
#include <string_view>
#include <vector>

namespace depthcue::app {

// Wall-clock timings of repeated runs of one benchmark case, in milliseconds.
struct Timing {
  std::vector<double> runsMs;
  double medianMs() const;
  double minMs() const;
  double maxMs() const;
};

// Runs `work` `repeats` times (after one untimed warm-up when `warmUp`) and times each run.
template <typename Work>
Timing timeRuns(int repeats, Work&& work, bool warmUp = true) {
  if (warmUp) {
    work();
  }
  Timing timing;
  for (int i = 0; i < repeats; ++i) {
    const auto start = std::chrono::steady_clock::now();
    work();
    const auto stop = std::chrono::steady_clock::now();
    timing.runsMs.push_back(std::chrono::duration<double, std::milli>(stop - start).count());
  }
  return timing;
}

// The --frames count of a benchmark, checked after args.finish(): a value outside
// [1, maxFrames] fails (usage error) with `message`, where "{}" stands for the value given.
int checkedFrameCount(const Args& args, long long frames, long long maxFrames,
                      std::string_view message);

// One line naming the machine: CPU model, logical cores, host name (benchmarks print it).
std::string machineDescription();

} // namespace depthcue::app
