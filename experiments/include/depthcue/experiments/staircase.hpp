#pragma once

// An n-up/m-down staircase (Levitt 1971) as defined by a protocol's <staircase>
// (protocols::StaircaseDefinition):
// - after `down` consecutive correct answers the level steps down (harder), after `up`
//   consecutive wrong ones it steps up (easier); a step resets both run counters;
// - the step is stepSizes[min(reversals, size − 1)], on a linear scale (level ± step) or a
//   log10 scale (level · 10^(±step)); the level is clamped to [min, max];
// - a reversal is a step whose direction differs from the previous step's; its level is the
//   level before the step (the turning point);
// - it has finished after stopReversals reversals (when given) or maxTrials trials;
// - threshold = mean of the last K reversal levels (log scale: geometric mean), once there
//   are K.
// A 1-up/m-down rule converges on P(correct) = 0.5^(1/m) (Levitt): 2-down 70.7 %, 3-down 79.4 %.

#include "depthcue/protocols/protocol.hpp"

#include <optional>
#include <string>
#include <vector>

namespace depthcue::experiments {

class Staircase {
public:
  explicit Staircase(protocols::StaircaseDefinition definition);

  // The level for the next trial.
  double level() const { return level_; }
  // Records the answer at the current level() and moves the level. Throws DomainError when
  // the staircase has finished.
  void record(bool correct);
  bool finished() const;

  int trials() const { return static_cast<int>(history_.size()); }
  int reversals() const { return static_cast<int>(reversalLevels_.size()); }
  const std::vector<double>& reversalLevels() const { return reversalLevels_; }
  // Mean of the last K reversal levels; nullopt before K reversals.
  std::optional<double> threshold() const;

  const protocols::StaircaseDefinition& definition() const { return definition_; }

  // The whole state as one line: "staircase/1;" then "<level>:<0|1>;" per recorded trial
  // (levels in {:.17g}). restore() replays the answers, so the state is restored exactly.
  std::string serialize() const;
  // Rebuilds the staircase from `state` (written by serialize() for the same definition).
  // Throws InputError when the text is malformed or its levels do not match a replay.
  static Staircase restore(protocols::StaircaseDefinition definition, std::string_view state);

private:
  struct Answer {
    double level = 0.0;
    bool correct = false;
  };

  double stepped(double level, int direction, double step) const;

  protocols::StaircaseDefinition definition_;
  double level_ = 0.0;
  int correctRun_ = 0;
  int wrongRun_ = 0;
  int lastDirection_ = 0; // −1 down, +1 up, 0 no step yet
  std::vector<double> reversalLevels_;
  std::vector<Answer> history_;
};

} // namespace depthcue::experiments
