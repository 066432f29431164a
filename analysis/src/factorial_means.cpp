#include "depthcue/analysis/comparisons.hpp"
#include "depthcue/analysis/distributions.hpp"
#include "depthcue/analysis/factorial_anova.hpp"
#include "depthcue/core/error.hpp"

#include <cmath>
#include <fmt/format.h>

namespace depthcue::analysis {

namespace {

constexpr const char* kTest = "estimated marginal means";

using Vector = std::vector<double>;

} // namespace

FactorialMeans factorialMeans(const FactorialDesign& design, const FactorialData& data, bool within,
                              std::size_t factor, EmmAdjust adjust, double confidence) {
  const std::vector<std::size_t>& kinds = within ? design.withinLevels : design.betweenLevels;
  if (factor >= kinds.size()) {
    throw DomainError(
        fmt::format("{}: no {} factor {}", kTest, within ? "within" : "between", factor + 1));
  }
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw DomainError(fmt::format("{}: confidence must lie in (0, 1), got {}", kTest, confidence));
  }
  // The ANOVA validates the data and the design (every between cell filled, residual df).
  const FactorialAnova anova = factorialAnova(design, data, SumOfSquaresType::III);
  const double dfRes = anova.residualDf;
  const std::size_t n = data.values.size();
  const std::size_t m = data.values.front().size();
  const double shift = data.values.front().front();

  // Between cells: their means of every within cell and their unit counts.
  std::size_t cells = 1;
  for (const std::size_t l : design.betweenLevels) {
    cells *= l;
  }
  const auto cellOf = [&](const std::vector<std::size_t>& levels) {
    std::size_t index = 0;
    for (std::size_t f = 0; f < levels.size(); ++f) {
      index = index * design.betweenLevels[f] + levels[f];
    }
    return index;
  };
  std::vector<Vector> mean(cells, Vector(m, 0.0));
  std::vector<double> count(cells, 0.0);
  for (std::size_t u = 0; u < n; ++u) {
    const std::size_t c = cellOf(data.between[u]);
    count[c] += 1.0;
    for (std::size_t j = 0; j < m; ++j) {
      mean[c][j] += data.values[u][j] - shift;
    }
  }
  for (std::size_t c = 0; c < cells; ++c) {
    for (double& v : mean[c]) {
      v /= count[c];
    }
  }
  // S: the pooled within-cell covariance of the cell values.
  std::vector<Vector> s(m, Vector(m, 0.0));
  for (std::size_t u = 0; u < n; ++u) {
    const Vector& centre = mean[cellOf(data.between[u])];
    for (std::size_t a = 0; a < m; ++a) {
      const double da = data.values[u][a] - shift - centre[a];
      for (std::size_t b = 0; b < m; ++b) {
        s[a][b] += da * (data.values[u][b] - shift - centre[b]) / dfRes;
      }
    }
  }
  const auto quadratic = [&](const Vector& l) {
    double q = 0.0;
    for (std::size_t a = 0; a < m; ++a) {
      for (std::size_t b = 0; b < m; ++b) {
        q += l[a] * s[a][b] * l[b];
      }
    }
    return q;
  };

  // A level's weights: over the within cells (L) and over the between cells (w_c).
  const std::size_t k = kinds[factor];
  struct Weights {
    Vector within, between;
  };
  std::vector<Weights> weights(k);
  for (std::size_t level = 0; level < k; ++level) {
    Weights& w = weights[level];
    w.within.assign(m, 0.0);
    w.between.assign(cells, 0.0);
    if (within) {
      // Cell j's level of this within factor (cells row-major, the first factor slowest).
      std::size_t stride = 1;
      for (std::size_t f = factor + 1; f < design.withinLevels.size(); ++f) {
        stride *= design.withinLevels[f];
      }
      for (std::size_t j = 0; j < m; ++j) {
        w.within[j] =
            (j / stride) % k == level ? static_cast<double>(k) / static_cast<double>(m) : 0.0;
      }
      std::fill(w.between.begin(), w.between.end(), 1.0 / static_cast<double>(cells));
    } else {
      std::fill(w.within.begin(), w.within.end(), 1.0 / static_cast<double>(m));
      std::size_t stride = 1;
      for (std::size_t f = factor + 1; f < design.betweenLevels.size(); ++f) {
        stride *= design.betweenLevels[f];
      }
      for (std::size_t c = 0; c < cells; ++c) {
        w.between[c] =
            (c / stride) % k == level ? static_cast<double>(k) / static_cast<double>(cells) : 0.0;
      }
    }
  }
  // estimate and variance of Σ_c w_c ȳ_c · L, and of a difference of two levels. A within
  // contrast shares its cells' units; a between one compares disjoint cells.
  const auto estimate = [&](const Weights& w) {
    double e = 0.0;
    for (std::size_t c = 0; c < cells; ++c) {
      for (std::size_t j = 0; j < m; ++j) {
        e += w.between[c] * mean[c][j] * w.within[j];
      }
    }
    return e;
  };
  const auto variance = [&](const Vector& between, const Vector& l) {
    double v = 0.0;
    const double q = quadratic(l);
    for (std::size_t c = 0; c < cells; ++c) {
      v += between[c] * between[c] * q / count[c];
    }
    return v;
  };

  FactorialMeans out;
  out.within = within;
  out.factor = factor;
  out.adjust = adjust;
  out.confidence = confidence;
  const double tCritical = studentTQuantile(0.5 + confidence / 2.0, dfRes);
  for (const Weights& w : weights) {
    FactorialMeans::Level level;
    level.mean = estimate(w) + shift;
    level.se = std::sqrt(variance(w.between, w.within));
    level.df = dfRes;
    level.ciLow = level.mean - tCritical * level.se;
    level.ciHigh = level.mean + tCritical * level.se;
    out.levels.push_back(level);
  }
  std::vector<double> rawP;
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t j = i + 1; j < k; ++j) {
      EmmPair pair;
      pair.first = i;
      pair.second = j;
      pair.estimate = out.levels[i].mean - out.levels[j].mean;
      double v = 0.0;
      if (within) {
        Vector l(m);
        for (std::size_t a = 0; a < m; ++a) {
          l[a] = weights[i].within[a] - weights[j].within[a];
        }
        v = variance(weights[i].between, l);
        pair.estimate = estimate(Weights{l, weights[i].between});
      } else {
        v = variance(weights[i].between, weights[i].within) +
            variance(weights[j].between, weights[j].within);
      }
      pair.se = std::sqrt(v);
      pair.df = dfRes;
      pair.t = pair.estimate / pair.se;
      pair.p = studentTTwoSidedP(pair.t, dfRes);
      if (adjust == EmmAdjust::Tukey) {
        pair.pAdjusted = studentizedRangeUpperP(std::sqrt(2.0) * std::abs(pair.t),
                                                static_cast<double>(k), dfRes);
      }
      rawP.push_back(pair.p);
      out.pairs.push_back(pair);
    }
  }
  if (adjust != EmmAdjust::Tukey) {
    const PAdjust method = adjust == EmmAdjust::Holm         ? PAdjust::Holm
                           : adjust == EmmAdjust::Bonferroni ? PAdjust::Bonferroni
                           : adjust == EmmAdjust::None       ? PAdjust::None
                                                             : PAdjust::BenjaminiHochberg;
    const std::vector<double> adjusted = adjustP(rawP, method);
    for (std::size_t i = 0; i < out.pairs.size(); ++i) {
      out.pairs[i].pAdjusted = adjusted[i];
    }
  }
  return out;
}

} // namespace depthcue::analysis
