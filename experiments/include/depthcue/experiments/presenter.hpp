#pragma once

// What shows a trial to the subject, and the clock its flips are timed on. The headless path
// (EGL, a virtual clock: frame f at exactly f / rate) and the subject window (a real screen,
// std::chrono::steady_clock) both implement Presenter; the session runner never sees which.
//
// The session clock is documented once, here: seconds on std::chrono::steady_clock, which is
// CLOCK_MONOTONIC on Linux (never stepped by NTP or the user), counted from the clock's own
// epoch (boot). Flips and answer events are stamped on it; reaction time is the answer's
// stamp minus the first flip's.

#include "depthcue/experiments/controller.hpp"
#include "depthcue/experiments/trial_plan.hpp"
#include "depthcue/protocols/protocol.hpp"

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace depthcue::experiments {

class Clock {
public:
  virtual ~Clock() = default;
  virtual double nowS() const = 0;
  virtual std::string description() const = 0; // for the sidecar's "clock"
};

// std::chrono::steady_clock in seconds.
class SteadyClock final : public Clock {
public:
  double nowS() const override;
  std::string description() const override;
};

// One presented frame: when it reached the screen on the session clock, and refreshes missed
// inside it (a light field frame is several framelet flips; the presenter counts late ones).
struct Flip {
  double timeS = 0.0;
  int droppedWithin = 0;
};

class Presenter {
public:
  virtual ~Presenter() = default;
  // Uploads the trial's scene once per trial; an empty PreparedTrial shows black.
  virtual void setTrial(const PreparedTrial& trial) = 0;
  // Draws the frame at `exposureTimeS` after the stimulus began and shows it; returns the
  // flip's time on the session clock.
  virtual Flip present(double exposureTimeS) = 0;
  // True when flips are real (their times measured); false on a virtual clock, where no
  // frame can be late and frames_dropped stays empty.
  virtual bool measuresFlips() const = 0;
};

// What presenting one trial's exposure measured.
struct Presentation {
  int framesShown = 0;
  double exposureMs = 0.0;          // framesShown / refresh rate
  std::vector<double> flipTimesS;   // every exposure flip, on the session clock
  std::optional<int> framesDropped; // empty when flips are not measured
  std::optional<double> onsetS;     // the first flip, when measured
  double renderMs = 0.0;            // wall-clock time the exposure took to render here
  std::string startedUtc;           // when the trial began
};

// Frames whose interval from the previous flip exceeds 1.5 refresh periods, counted as the
// refreshes they missed (an interval of 2.6 periods missed 2; the first flip has none).
int countDroppedFrames(std::span<const double> flipTimesS, double refreshHz);

// Presents an exposure of `frames` frames at `refreshHz` (frame f at f / refreshHz of
// exposure time), then, for <exposure after="black">, one black frame. Measures flips,
// drops and render time.
Presentation presentExposure(Presenter& presenter, const PreparedTrial& trial, int frames,
                             double refreshHz, protocols::AfterExposure after);

} // namespace depthcue::experiments
