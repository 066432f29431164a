#pragma once

// QUEST (Watson & Pelli 1983) as defined by a protocol's <quest> (protocols::QuestDefinition).
//
// The unknown is the log10 threshold T. The posterior lives on a grid of log10 levels
//   t_i = log10(startLevel) + i · grainLog10,  i = −h .. h,  h = round(rangeLog10 / 2 / grain)
// starting from a Gaussian prior exp(−½ ((t − log10 startLevel) / startSdLog10)²).
// The psychometric function (Weibull, as in QUEST) at log level x for threshold T is
//   p(x) = δ·γ + (1 − δ)·(1 − (1 − γ)·exp(−10^(β·(x − T + ε))))
// where ε is chosen so that p(T) = pThreshold:
//   ε = log10(−ln A) / β,  A = (1 − δ − pThreshold + δγ) / ((1 − δ)(1 − γ)).
// Each answer multiplies the posterior by p(x − T) (correct) or 1 − p(x − T) (wrong), then
// the posterior is renormalised to sum 1 (only for numerical range; the estimates are ratios).
//
// Next level: 10^(posterior mean) (placement mean, Watson & Pelli's recommendation via King-
// Smith et al. 1994), 10^(posterior mode), or 10^(posterior quantile q) — clamped to
// [min, max]. Final estimate: 10^(posterior mean), with the posterior SD of log10 T.

#include "depthcue/protocols/protocol.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace depthcue::experiments {

class Quest {
public:
  explicit Quest(protocols::QuestDefinition definition);

  // The level for the next trial (by the definition's placement), in the parameter's units.
  double level() const;
  // Records an answer at `level` (normally level(); any level > 0 is allowed). Throws
  // DomainError when finished or level <= 0.
  void record(double level, bool correct);
  bool finished() const { return trials() >= definition_.maxTrials; }
  int trials() const { return static_cast<int>(history_.size()); }

  // Posterior summaries of log10 T.
  double meanLog10() const;
  double modeLog10() const;
  // q in (0, 1). As Psychtoolbox's QuestQuantile: the cumulative posterior at grid point i
  // includes i's mass, and the quantile interpolates it linearly between the grid points where
  // it grows (so a symmetric posterior's median lies half a grain below its centre); below the
  // first point's mass, the first grid point.
  double quantileLog10(double q) const;
  double sdLog10() const;
  // Final estimate: 10^meanLog10().
  double threshold() const;

  // p(correct) at log10 level x when log10 T = t (the function above).
  double pCorrect(double xLog10, double tLog10) const;

  const protocols::QuestDefinition& definition() const { return definition_; }
  const std::vector<double>& gridLog10() const { return grid_; }
  const std::vector<double>& posterior() const { return posterior_; }

  // "quest/1;" followed by "<level>:<0|1>;" per recorded trial (levels in {:.17g}); restore()
  // replays the answers, so the posterior is restored bit for bit.
  std::string serialize() const;
  static Quest restore(protocols::QuestDefinition definition, std::string_view state);

private:
  struct Answer {
    double level = 0.0;
    bool correct = false;
  };

  protocols::QuestDefinition definition_;
  double epsilon_ = 0.0;
  std::vector<double> grid_;
  std::vector<double> posterior_;
  std::vector<Answer> history_;
};

} // namespace depthcue::experiments
