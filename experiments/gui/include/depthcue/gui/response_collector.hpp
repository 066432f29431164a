#pragma once

// Turns a subject's key events into the trial's answer, by the protocol's <responses>: key
// responses by key name, or a number typed as digits (Backspace corrects, Enter/Return
// submits). Plain logic on key names and session-clock times, so tests need no window.
//
// Rules:
// - auto-repeated presses never answer;
// - a key already down when the stimulus's first frame flipped does not answer until it has
//   been released and pressed again (a key held from the last trial is no answer to this one);
// - response keys pressed after the trial began but before that flip do not answer either:
//   they are counted (early_responses) so the row says that the subject anticipated;
// - the reaction time runs from the first flip to the answering press (the Enter that submits
//   a number).

#include "depthcue/experiments/controller.hpp"
#include "depthcue/protocols/protocol.hpp"

#include <optional>
#include <set>
#include <string>
#include <string_view>

namespace depthcue::gui {

enum class EntryKind {
  Keys,   // <key> responses
  Number, // <number>: whole numbers within its range
  Text,   // the experimenter's entry of a focus setting: digits, '.', '-'
};

class ResponseCollector {
public:
  ResponseCollector(const protocols::ResponseMapping& responses, EntryKind kind);

  // A new trial: forgets the typed text and early presses, keeps what is held down.
  void beginTrial();
  void stimulusOnset(double onsetS);
  bool afterOnset() const { return onsetS_.has_value(); }

  // A key pressed (its protocol name; empty for keys no protocol names) at `timeS`. Returns
  // the answer when this press completes one.
  std::optional<experiments::Answer> keyPressed(std::string_view keyName, bool autoRepeat,
                                                double timeS);
  void keyReleased(std::string_view keyName, bool autoRepeat);

  const std::string& typed() const { return typed_; } // the number or text being entered
  int earlyResponses() const { return early_; }
  // Why the last Enter did not submit ("" when it did or none came): shown to the subject.
  const std::string& entryProblem() const { return problem_; }

private:
  std::optional<experiments::Answer> answered(std::string response, double timeS) const;
  std::optional<experiments::Answer> typedKey(std::string_view keyName, double timeS);

  const protocols::ResponseMapping& responses_;
  EntryKind kind_;
  std::optional<double> onsetS_;
  std::set<std::string, std::less<>> held_;        // keys down now
  std::set<std::string, std::less<>> heldAtOnset_; // down at the first flip, not yet released
  std::string typed_;
  std::string problem_;
  int early_ = 0;
};

} // namespace depthcue::gui
