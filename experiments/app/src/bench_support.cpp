#include "depthcue/app/bench_support.hpp"

#include "depthcue/analysis/descriptives.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <fstream>
#include <thread>
#include <unistd.h>

namespace depthcue::app {

double Timing::medianMs() const {
  return analysis::median(runsMs).value_or(0.0);
}

double Timing::minMs() const {
  return runsMs.empty() ? 0.0 : *std::min_element(runsMs.begin(), runsMs.end());
}

double Timing::maxMs() const {
  return runsMs.empty() ? 0.0 : *std::max_element(runsMs.begin(), runsMs.end());
}

int checkedFrameCount(const Args& args, long long frames, long long maxFrames,
                      std::string_view message) {
  if (frames < 1 || frames > maxFrames) {
    args.fail(fmt::format(fmt::runtime(message), frames));
  }
  return static_cast<int>(frames);
}

std::string machineDescription() {
  std::string model = "unknown CPU";
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);) {
    if (line.starts_with("model name")) {
      auto colon = line.find(':');
      if (colon != std::string::npos) {
        model = line.substr(line.find_first_not_of(' ', colon + 1));
      }
      break;
    }
  }
  char host[256] = {};
  if (gethostname(host, sizeof host - 1) != 0) {
    host[0] = '\0';
  }
  return fmt::format("{}, {} logical cores, host {}", model, std::thread::hardware_concurrency(),
                     host[0] != '\0' ? host : "unknown");
}

} // namespace depthcue::app
