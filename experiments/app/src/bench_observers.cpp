#include "benchmark_list.hpp"

#include "depthcue/app/bench_support.hpp"
#include "depthcue/app/data_paths.hpp"
#include "depthcue/experiments/image_observer.hpp"
#include "depthcue/experiments/session.hpp"
#include "depthcue/experiments/session_runner.hpp"
#include "depthcue/experiments/session_setup.hpp"
#include "depthcue/renderer/gl_context.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <ostream>

namespace depthcue::app {

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

struct Case {
  const char* name;     // for --case
  const char* protocol; // under protocols/experiments
  const char* display;  // under protocols/displays
};

// The predicted studies of the README: the cylinder on the study's three displays and the
// perspective monitor, depth discrimination at small depths on three.
constexpr Case kCases[] = {
    {"cylinder/light-field", "rotating_cylinder.xml", "holovizio-96.xml"},
    {"cylinder/stereo", "rotating_cylinder.xml", "stereo-monitor.xml"},
    {"cylinder/2d-orthographic", "rotating_cylinder.xml", "monitor-2d-orthographic.xml"},
    {"cylinder/2d-perspective", "rotating_cylinder.xml", "monitor-2d.xml"},
    {"depth/light-field", "depth_discrimination_fine.xml", "holovizio-96.xml"},
    {"depth/stereo", "depth_discrimination_fine.xml", "stereo-monitor.xml"},
    {"depth/2d-perspective", "depth_discrimination_fine.xml", "monitor-2d.xml"},
};

// Each trial as the headless session shows it (the same presenter, every exposure frame,
// the observer watching), timed in two parts: the session's rendering, and what the image
// observer adds (its eyes' images, its measurements, its decision).
int runObserversBench(Args& args, Streams& io) {
  const long long trialsGiven = args.integer("trials").value_or(3);
  const std::optional<std::string> only = args.option("case");
  args.finish();
  const int trials =
      checkedFrameCount(args, trialsGiven, 1000, "--trials must be between 1 and 1000");
  if (only && std::none_of(std::begin(kCases), std::end(kCases),
                           [&](const Case& c) { return *only == c.name; })) {
    std::string names;
    for (const Case& c : kCases) {
      names += (names.empty() ? "" : ", ") + std::string(c.name);
    }
    args.fail(fmt::format("--case '{}': unknown (known: {})", *only, names));
  }
  renderer::GlContext context;
  io.out << fmt::format("GL: {} / {} / {}\n", context.info().vendor, context.info().renderer,
                        context.info().version);
  io.out << fmt::format("{} trials per case (the first planned trials of subject 1); medians "
                        "per trial\n\n",
                        trials);
  io.out << fmt::format("{:<24} {:<28} {:>6} {:>12} {:>12} {:>8} {:>9} {:>11}\n", "case", "display",
                        "frames", "render ms", "observer ms", "ratio", "correct", "200 trials");
  for (const Case& c : kCases) {
    if (only && *only != c.name) {
      continue;
    }
    const std::string displayFile =
        bundledFile(fmt::format("protocols/displays/{}", c.display)).string();
    const protocols::Protocol protocol = experiments::loadProtocolOn(
        bundledFile(fmt::format("protocols/experiments/{}", c.protocol)).string(), displayFile);
    const auto controller = experiments::configuredController(protocol);
    const experiments::TrialPlan plan = experiments::planTrials(protocol, 1);
    experiments::HeadlessPresenter presenter(protocol.display());
    experiments::ImageObserver observer(protocol, "S1");
    Timing renderTiming, observerTiming; // filled trial by trial: render and observe interleave
    int correct = 0;
    const int count = std::min<int>(trials, static_cast<int>(plan.trials.size()));
    for (int i = 0; i < count; ++i) {
      const experiments::RegeneratedTrial shown = experiments::regenerateTrial(
          *controller, plan, plan.trials[static_cast<std::size_t>(i)], std::nullopt);
      double rendering = 0.0, observing = 0.0;
      auto start = Clock::now();
      presenter.setTrial(shown.prepared);
      rendering += msSince(start);
      for (int f = 0; f < plan.exposure.frames; ++f) {
        const double t = f / plan.exposure.refreshHz;
        start = Clock::now();
        presenter.present(t);
        rendering += msSince(start);
        start = Clock::now();
        observer.seeFrame(presenter.lastFrame(), t);
        observing += msSince(start);
      }
      const experiments::ObserverQuestion question =
          experiments::exposureQuestion(shown, protocol, plan);
      start = Clock::now();
      const auto answer = observer.answer(question);
      observing += msSince(start);
      correct += answer && answer->response == shown.prepared.expected ? 1 : 0;
      renderTiming.runsMs.push_back(rendering);
      observerTiming.runsMs.push_back(observing);
    }
    const double r = renderTiming.medianMs();
    const double o = observerTiming.medianMs();
    io.out << fmt::format("{:<24} {:<28} {:>6} {:>12.1f} {:>12.1f} {:>8.2f} {:>5}/{:<3} {:>9.1f} "
                          "min\n",
                          c.name, c.display, plan.exposure.frames, r, o, o / r, correct, count,
                          200.0 * (r + o) / 60000.0);
  }
  io.out << "\nratio: observer time / session rendering time of the same trials (the observer's "
            "cost against the\nrendering any headless session pays); 200 trials: the minutes a "
            "200-trial predicted study takes here.\n";
  return 0;
}

} // namespace

const Benchmark& observersBenchmark() {
  static const Benchmark benchmark{"observers",
                                   "time per trial of the image-computable observers per display "
                                   "(--trials N, default 3; --case NAME)",
                                   runObserversBench};
  return benchmark;
}

} // namespace depthcue::app
