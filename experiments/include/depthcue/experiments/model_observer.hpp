#pragma once

// A seeded model observer for headless sessions. Its answers follow the protocol's
// <model-observer> for the session's display kind:
//   psychometric: P(correct) = guess + (1 − guess − lapse)·F(level; mu, sigma), level the
//     trial's stimulus level (depth-discrimination: the depth difference d in mm);
//   accuracy: P(correct) = pCorrect, whatever the stimulus.
// A wrong key answer is drawn uniformly among the other key responses. A wrong count (number
// responses) is off by 1 + |round(N(0, countErrorSd))| with a random sign, kept inside the
// response range (the sign flips where one side would leave it; where both would, the answer
// is the range's bound on the side with more room). Reaction times are
// log-normal: rt = medianMs · exp(spread · N(0, 1)).
//
// Every trial draws from its own generator,
//   Random(deriveTrialSeed(observerSeed, trial index)),  observerSeed =
//   deriveStreamSeed(<model-observer seed>, FNV-1a 64 of the subject id),
// in the order: correct (chance), wrong alternative (below / count offset), reaction time
// (normal) — so answers depend only on the subject and the trial, and a resumed session
// gets the answers an uninterrupted one would.

#include "depthcue/experiments/observer.hpp"

#include <cstdint>
#include <string>

namespace depthcue::experiments {

class ModelObserver final : public Observer {
public:
  // Throws InputError "PROTOCOL: has no <model-observer display=\"monitor-2d\"> (needed by
  // --observer model)" when the protocol has none for the kind, and XmlError at a raw
  // parameter it does not know or that is out of range (countErrorSd >= 0).
  ModelObserver(const protocols::Protocol& protocol, protocols::DisplayKind display,
                std::string subjectId);

  std::string description() const override;
  void showScreen(ScreenKind, std::string_view) override {}
  std::optional<Answer> answer(const ObserverQuestion& question) override;

  // The probability of a correct answer for a trial (throws InputError when a psychometric
  // model meets a trial without a stimulus level).
  double pCorrect(const PreparedTrial& trial) const;
  std::uint64_t observerSeed() const { return observerSeed_; }

private:
  protocols::ModelObserverDefinition definition_;
  std::string subjectId_;
  std::string protocolName_;
  std::uint64_t observerSeed_ = 0;
  double countErrorSd_ = 1.0;
};

// FNV-1a 64 of a text (the subject id's share of the observer seed).
std::uint64_t fnv1a64(std::string_view text);

// The experimenter's entries for experiments without a subject answer (focus squares): the
// focus setting recorded for each trial, taken from `settings` by trial index when given
// (`--focus-settings`), else from the trial's `focusSetting` factor level. Throws InputError
// when neither gives one.
class ListedSettingsObserver final : public Observer {
public:
  explicit ListedSettingsObserver(std::vector<std::string> settings);
  std::string description() const override;
  void showScreen(ScreenKind, std::string_view) override {}
  std::optional<Answer> answer(const ObserverQuestion& question) override;

private:
  std::vector<std::string> settings_;
};

} // namespace depthcue::experiments
