#pragma once

// Who answers a trial: a person through the GUI (a later issue implements this interface),
// a seeded model observer in headless runs, or — for experiments without a subject answer —
// the experimenter's entries (the focus setting of each photograph).

#include "depthcue/experiments/controller.hpp"
#include "depthcue/protocols/protocol.hpp"
#include "depthcue/renderer/frame_images.hpp"

#include <optional>
#include <string>
#include <string_view>

namespace depthcue::experiments {

// Everything an observer may know about the trial it answers. A model observer reads the
// stimulus level and the expected response to simulate a psychometric function; a GUI shows
// the response options.
struct ObserverQuestion {
  const TrialSpec& spec;
  const PreparedTrial& trial;
  const protocols::ResponseMapping& responses;
  protocols::DisplayKind display;
  int framesShown = 0;
  double exposureMs = 0.0;
  // What the display shows between the exposure and the answer (<exposure after>): a black
  // frame (the session has presented it when the question comes), or the last frame held.
  protocols::AfterExposure after = protocols::AfterExposure::Black;
};

enum class ScreenKind { Instructions, AfterPractice, Break, End };

class Observer {
public:
  virtual ~Observer() = default;
  // For the provenance sidecar, e.g. "model observer (light-field, seed 7, subject S01)".
  virtual std::string description() const = 0;
  // An instruction, break or end screen; returns when the subject continues.
  virtual void showScreen(ScreenKind kind, std::string_view text) = 0;
  // Observers that answer from the pixels (the image observer) see every exposure frame the
  // headless session presents, in order, with its time from the exposure's start, before
  // answer() is asked; the black frame after the exposure is not one of them. The rest
  // ignore frames.
  virtual bool watchesFrames() const { return false; }
  virtual void seeFrame(const renderer::PresentedFrame& /*frame*/, double /*exposureTimeS*/) {}
  // The answer after the exposure; nullopt aborts the session (the trial is not recorded).
  virtual std::optional<Answer> answer(const ObserverQuestion& question) = 0;
};

} // namespace depthcue::experiments
