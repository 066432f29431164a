#include "benchmark_list.hpp"
#include "gui_support.hpp"

#include "depthcue/app/bench_support.hpp"
#include "depthcue/app/data_paths.hpp"
#include "depthcue/core/sha256.hpp"
#include "depthcue/experiments/controller.hpp"
#include "depthcue/experiments/presenter.hpp"
#include "depthcue/experiments/session.hpp"
#include "depthcue/gui/subject_window.hpp"
#include "depthcue/protocols/protocol.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numeric>
#include <ostream>

namespace depthcue::app {

namespace {

struct FlipStats {
  std::size_t flips = 0;
  double medianMs = 0, meanMs = 0, sdMs = 0, minMs = 0, maxMs = 0, p99Ms = 0;
  int dropped = 0;
};

FlipStats statsOf(const std::vector<double>& stampsS, double refreshHz) {
  std::vector<double> ms;
  for (std::size_t i = 1; i < stampsS.size(); ++i) {
    ms.push_back((stampsS[i] - stampsS[i - 1]) * 1000.0);
  }
  FlipStats s;
  s.flips = stampsS.size();
  if (ms.empty()) {
    return s;
  }
  std::vector<double> sorted = ms;
  std::sort(sorted.begin(), sorted.end());
  const auto quantile = [&](double p) {
    return sorted[static_cast<std::size_t>(
        std::lround(p * static_cast<double>(sorted.size() - 1)))];
  };
  s.medianMs = quantile(0.5);
  s.p99Ms = quantile(0.99);
  s.minMs = sorted.front();
  s.maxMs = sorted.back();
  s.meanMs = std::accumulate(ms.begin(), ms.end(), 0.0) / static_cast<double>(ms.size());
  double ss = 0.0;
  for (const double v : ms) {
    ss += (v - s.meanMs) * (v - s.meanMs);
  }
  s.sdMs = ms.size() > 1 ? std::sqrt(ss / static_cast<double>(ms.size() - 1)) : 0.0;
  s.dropped = experiments::countDroppedFrames(stampsS, refreshHz);
  return s;
}

// Flips the window for `seconds`, one frame per refresh period of exposure time.
std::vector<double> flipFor(gui::SubjectWindow& window, const experiments::PreparedTrial& trial,
                            double seconds, double refreshHz) {
  window.setTrial(trial);
  std::vector<double> stamps;
  const auto frames = static_cast<int>(std::lround(seconds * refreshHz));
  for (int f = 0; f < frames; ++f) {
    stamps.push_back(window.present(static_cast<double>(f) / refreshHz).timeS);
  }
  return stamps;
}

int runPresentationBench(Args& args, Streams& io) {
  const std::string protocolFile =
      args.option("protocol").value_or(bundledFile("protocols/experiments/demo.xml"));
  const auto displayFile = args.option("display");
  const double seconds = args.number("seconds").value_or(5.0);
  gui::SubjectWindowOptions windowOptions = subjectWindowOptions(args);
  args.finish();
  if (!(seconds > 0.0 && seconds <= 600.0)) {
    args.fail("--seconds must be above 0 and at most 600");
  }
  protocols::Protocol protocol = protocols::loadProtocol(protocolFile);
  const std::string display =
      displayFile.value_or(bundledFile("protocols/displays/monitor-2d.xml"));
  protocol = protocol.withDisplay(protocols::loadDisplay(display), sha256FileHex(display));
  const auto controller = experiments::makeController(protocol.controller());
  controller->configure(protocol);
  const experiments::TrialPlan plan = experiments::planTrials(protocol, 1);
  const experiments::RegeneratedTrial trial =
      experiments::regenerateTrial(*controller, plan, plan.trials.front(), std::nullopt);

  ensureGuiApplication(args);
  gui::SubjectWindow window(protocol.display(), windowOptions);
  window.open();
  const gui::PresentationTiming& timing = window.timing();
  const double refreshHz = plan.exposure.refreshHz;
  io.out << fmt::format("GL: {} / {} / {}\n", window.glVendor(), window.glRenderer(),
                        window.glVersion());
  io.out << fmt::format("screen: {}\n", window.screenDescription());
  io.out << fmt::format(
      "display: {} ({}), nominal {:.4g} Hz, measured {}\n", protocol.display().name(),
      protocols::displayKindName(protocol.display().kind()), refreshHz,
      timing.measuredRefreshHz ? fmt::format("{:.4f} Hz", *timing.measuredRefreshHz)
                               : std::string("none (no vertical-blank sync)"));
  io.out << fmt::format("vertical blank: {}\n", timing.vblankTiming);
  io.out << fmt::format("{:.3g} s of full-screen flips per case, frames due every {:.3f} ms\n\n",
                        seconds, 1000.0 / refreshHz);
  io.out << fmt::format("{:<34}{:>7}{:>10}{:>9}{:>9}{:>9}{:>9}{:>9}{:>8}\n", "case", "flips",
                        "median", "mean", "SD", "min", "p99", "max", "drops");
  const auto print = [&](const std::string& name, const FlipStats& s) {
    io.out << fmt::format("{:<34}{:>7}{:>8.3f}ms{:>9.3f}{:>9.3f}{:>9.3f}{:>9.3f}{:>9.3f}{:>8}\n",
                          name, s.flips, s.medianMs, s.meanMs, s.sdMs, s.minMs, s.p99Ms, s.maxMs,
                          s.dropped);
  };
  // The presentation path alone (a black frame), then the demo's first stimulus drawn through
  // the display every frame, measured in the same run on the same window.
  print("black frame (presentation only)",
        statsOf(flipFor(window, experiments::PreparedTrial{}, seconds, refreshHz), refreshHz));
  print("demo trial 0 through the display",
        statsOf(flipFor(window, trial.prepared, seconds, refreshHz), refreshHz));
  io.out << "\nflip intervals in ms (SD over successive flips); drops: refreshes missed "
            "(intervals > 1.5 periods).\n"
            "Published reference, not measured here: onset SD about 0.18 ms (Psychtoolbox) and "
            "0.34 ms (PsychoPy) on Linux with a GPU (Bridges et al. 2020, PeerJ 8:e9414).\n";
  return 0;
}

} // namespace

const Benchmark& presentationBenchmark() {
  static const Benchmark benchmark{
      "presentation",
      "flip intervals of a full-screen subject window [--seconds S --display FILE --screen N]",
      runPresentationBench};
  return benchmark;
}

} // namespace depthcue::app
