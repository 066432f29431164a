#include "depthcue/experiments/presenter.hpp"

#include "depthcue/results/provenance.hpp"

#include <chrono>
#include <cmath>

namespace depthcue::experiments {

double SteadyClock::nowS() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string SteadyClock::description() const {
  return "std::chrono::steady_clock (CLOCK_MONOTONIC), seconds since boot";
}

int countDroppedFrames(std::span<const double> flipTimesS, double refreshHz) {
  const double periodS = 1.0 / refreshHz;
  int dropped = 0;
  for (std::size_t i = 1; i < flipTimesS.size(); ++i) {
    const double periods = (flipTimesS[i] - flipTimesS[i - 1]) / periodS;
    if (periods > 1.5) {
      // An interval of k periods (rounded) means k - 1 refreshes showed the old frame again.
      dropped += static_cast<int>(std::lround(periods)) - 1;
    }
  }
  return dropped;
}

Presentation presentExposure(Presenter& presenter, const PreparedTrial& trial, int frames,
                             double refreshHz, protocols::AfterExposure after) {
  Presentation out;
  out.startedUtc = results::utcNow();
  const auto renderStart = std::chrono::steady_clock::now();
  presenter.setTrial(trial);
  out.flipTimesS.reserve(static_cast<std::size_t>(frames));
  int droppedWithin = 0;
  for (int f = 0; f < frames; ++f) {
    const Flip flip = presenter.present(static_cast<double>(f) / refreshHz);
    out.flipTimesS.push_back(flip.timeS);
    droppedWithin += flip.droppedWithin;
    ++out.framesShown;
  }
  out.renderMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - renderStart)
          .count();
  out.exposureMs = out.framesShown * 1000.0 / refreshHz;
  std::vector<double> flips = out.flipTimesS;
  if (after == protocols::AfterExposure::Black) {
    presenter.setTrial(PreparedTrial{});
    // The black flip ends the last stimulus frame: a late one means that frame stayed up too
    // long, which counts as a drop like any other.
    flips.push_back(presenter.present(static_cast<double>(frames) / refreshHz).timeS);
  }
  if (presenter.measuresFlips()) {
    out.framesDropped = countDroppedFrames(flips, refreshHz) + droppedWithin;
    if (!out.flipTimesS.empty()) {
      out.onsetS = out.flipTimesS.front();
    }
  }
  return out;
}

} // namespace depthcue::experiments
