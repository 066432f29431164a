#include "depthcue/experiments/quest.hpp"

#include "adaptive_history.hpp"

#include "depthcue/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace depthcue::experiments {

Quest::Quest(protocols::QuestDefinition definition) : definition_(std::move(definition)) {
  const auto& d = definition_;
  const double a =
      (1.0 - d.delta - d.pThreshold + d.delta * d.gamma) / ((1.0 - d.delta) * (1.0 - d.gamma));
  epsilon_ = std::log10(-std::log(a)) / d.beta;
  const double centre = std::log10(d.startLevel);
  const auto half = static_cast<long>(std::lround(d.rangeLog10 / 2.0 / d.grainLog10));
  for (long i = -half; i <= half; ++i) {
    const double t = centre + static_cast<double>(i) * d.grainLog10;
    const double z = (t - centre) / d.startSdLog10;
    grid_.push_back(t);
    posterior_.push_back(std::exp(-0.5 * z * z));
  }
}

double Quest::pCorrect(double xLog10, double tLog10) const {
  const auto& d = definition_;
  return d.delta * d.gamma +
         (1.0 - d.delta) *
             (1.0 -
              (1.0 - d.gamma) * std::exp(-std::pow(10.0, d.beta * (xLog10 - tLog10 + epsilon_))));
}

void Quest::record(double level, bool correct) {
  if (finished()) {
    throw DomainError(fmt::format("QUEST '{}' has finished; no more answers", definition_.id));
  }
  if (!(level > 0.0)) {
    throw DomainError(fmt::format("QUEST '{}': level {} is not > 0", definition_.id, level));
  }
  const double x = std::log10(level);
  double total = 0.0;
  for (std::size_t i = 0; i < grid_.size(); ++i) {
    const double p = pCorrect(x, grid_[i]);
    posterior_[i] *= correct ? p : 1.0 - p;
    total += posterior_[i];
  }
  // Renormalise only to keep the numbers in range; every summary is a ratio.
  if (total > 0.0) {
    for (double& p : posterior_) {
      p /= total;
    }
  }
  history_.push_back({level, correct});
}

double Quest::meanLog10() const {
  double sum = 0.0;
  double weighted = 0.0;
  for (std::size_t i = 0; i < grid_.size(); ++i) {
    sum += posterior_[i];
    weighted += posterior_[i] * grid_[i];
  }
  return weighted / sum;
}

double Quest::modeLog10() const {
  const auto best = std::max_element(posterior_.begin(), posterior_.end());
  return grid_[static_cast<std::size_t>(best - posterior_.begin())];
}

double Quest::quantileLog10(double q) const {
  if (!(q > 0.0 && q < 1.0)) {
    throw DomainError(fmt::format("QUEST quantile {} is not in (0, 1)", q));
  }
  // The cumulative sum at grid point i includes point i's mass (Psychtoolbox's cumsum), and
  // the quantile interpolates linearly between the grid points where the sum grows, so a
  // flat stretch (mass 0) does not stretch the interpolation.
  std::vector<double> cumulative(posterior_.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < posterior_.size(); ++i) {
    sum += posterior_[i];
    cumulative[i] = sum;
  }
  const double target = q * sum;
  if (target < cumulative.front()) {
    return grid_.front();
  }
  std::size_t below = 0; // the last point where the sum grew with cumulative <= target
  for (std::size_t i = 1; i < grid_.size(); ++i) {
    if (!(cumulative[i] > cumulative[below])) {
      continue; // no mass here: not a point of the interpolation
    }
    if (cumulative[i] >= target) {
      const double f = (target - cumulative[below]) / (cumulative[i] - cumulative[below]);
      return grid_[below] + f * (grid_[i] - grid_[below]);
    }
    below = i;
  }
  return grid_[below]; // all the mass at or before `below`
}

double Quest::sdLog10() const {
  const double mean = meanLog10();
  double sum = 0.0;
  double squares = 0.0;
  for (std::size_t i = 0; i < grid_.size(); ++i) {
    sum += posterior_[i];
    squares += posterior_[i] * (grid_[i] - mean) * (grid_[i] - mean);
  }
  return std::sqrt(squares / sum);
}

double Quest::threshold() const {
  return std::pow(10.0, meanLog10());
}

double Quest::level() const {
  double t = 0.0;
  switch (definition_.placement) {
  case protocols::QuestPlacement::Mean:
    t = meanLog10();
    break;
  case protocols::QuestPlacement::Mode:
    t = modeLog10();
    break;
  case protocols::QuestPlacement::Quantile:
    t = quantileLog10(*definition_.quantile);
    break;
  }
  return std::clamp(std::pow(10.0, t), definition_.min, definition_.max);
}

std::string Quest::serialize() const {
  return detail::formatHistory("quest/1;", history_);
}

Quest Quest::restore(protocols::QuestDefinition definition, std::string_view state) {
  Quest q(std::move(definition));
  for (const Answer& a : detail::parseHistory<Answer>(state, "quest/1;", "QUEST")) {
    if (q.finished()) {
      throw InputError(fmt::format("QUEST '{}' state has more answers than maxTrials {}",
                                   q.definition_.id, q.definition_.maxTrials));
    }
    if (!(a.level > 0.0)) {
      throw InputError(
          fmt::format("QUEST '{}' state: level {:.17g} is not > 0", q.definition_.id, a.level));
    }
    q.record(a.level, a.correct);
  }
  return q;
}

} // namespace depthcue::experiments
