#include "depthcue/experiments/staircase.hpp"

#include "adaptive_history.hpp"
#include "depthcue/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace depthcue::experiments {

Staircase::Staircase(protocols::StaircaseDefinition definition)
    : definition_(std::move(definition)), level_(definition_.start) {}

bool Staircase::finished() const {
  if (definition_.stopReversals && reversals() >= *definition_.stopReversals) {
    return true;
  }
  return trials() >= definition_.maxTrials;
}

double Staircase::stepped(double level, int direction, double step) const {
  const double next = definition_.scale == protocols::StepScale::Linear
                          ? level + direction * step
                          : level * std::pow(10.0, direction * step);
  return std::clamp(next, definition_.min, definition_.max);
}

void Staircase::record(bool correct) {
  if (finished()) {
    throw DomainError(fmt::format("staircase '{}' has finished; no more answers", definition_.id));
  }
  history_.push_back({level_, correct});
  int direction = 0;
  if (correct) {
    wrongRun_ = 0;
    if (++correctRun_ >= definition_.down) {
      direction = -1;
    }
  } else {
    correctRun_ = 0;
    if (++wrongRun_ >= definition_.up) {
      direction = +1;
    }
  }
  if (direction == 0) {
    return;
  }
  correctRun_ = 0;
  wrongRun_ = 0;
  if (lastDirection_ != 0 && direction != lastDirection_) {
    reversalLevels_.push_back(level_); // the turning point: the level before the new step
  }
  lastDirection_ = direction;
  const std::size_t stepIndex = std::min(reversalLevels_.size(), definition_.stepSizes.size() - 1);
  level_ = stepped(level_, direction, definition_.stepSizes[stepIndex]);
}

std::optional<double> Staircase::threshold() const {
  const auto k = static_cast<std::size_t>(definition_.thresholdReversals);
  if (reversalLevels_.size() < k) {
    return std::nullopt;
  }
  double sum = 0.0;
  for (std::size_t i = reversalLevels_.size() - k; i < reversalLevels_.size(); ++i) {
    sum += definition_.scale == protocols::StepScale::Linear ? reversalLevels_[i]
                                                             : std::log10(reversalLevels_[i]);
  }
  const double mean = sum / static_cast<double>(k);
  return definition_.scale == protocols::StepScale::Linear ? mean : std::pow(10.0, mean);
}

std::string Staircase::serialize() const {
  return detail::formatHistory("staircase/1;", history_);
}

Staircase Staircase::restore(protocols::StaircaseDefinition definition, std::string_view state) {
  Staircase s(std::move(definition));
  for (const Answer& a : detail::parseHistory<Answer>(state, "staircase/1;", "staircase")) {
    if (s.finished()) {
      throw InputError(fmt::format("staircase '{}' state has more answers than the staircase "
                                   "takes",
                                   s.definition_.id));
    }
    if (a.level != s.level_) {
      throw InputError(fmt::format("staircase '{}' state: answer {} was given at level {:.17g}, "
                                   "but replaying the answers gives {:.17g}",
                                   s.definition_.id, s.trials() + 1, a.level, s.level_));
    }
    s.record(a.correct);
  }
  return s;
}

} // namespace depthcue::experiments
