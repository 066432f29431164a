#include "depthcue/analysis/psychometric.hpp"

#include "boost_call.hpp"
#include "depthcue/analysis/distributions.hpp"
#include "depthcue/analysis/numerics.hpp"
#include "depthcue/analysis/optimize.hpp"
#include "depthcue/core/error.hpp"
#include "depthcue/core/random.hpp"

#include <algorithm>
#include <array>
#include <boost/math/special_functions/erf.hpp>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <numbers>
#include <utility>

namespace depthcue::analysis {
namespace {

// Internal parameters: location m and log scale ls of the standard F on u (u = x, or log x
// for the Weibull), guess g and lapse l. Index order of gradients and Hessians.
enum Param : std::size_t { M = 0, LS = 1, G = 2, L = 3 };
using Vec = std::array<double, 4>;
using Mat = std::array<Vec, 4>;

constexpr double probabilityFloor = 1e-300; // see the header: keeps log() finite
constexpr double sigmaLowFactor = 1e-6;     // sigma bounds, times the level range
constexpr double sigmaHighFactor = 1e3;
constexpr double muRangeFactor = 100.0; // m within 100 level ranges of the data
constexpr double guessMargin = 1e-6;    // keeps guess + lapse below 1

// The standard F at z with its complement, density f and density derivative f'.
struct Standard {
  double cdf, complement, density, densitySlope;
};

Standard standard(PsychometricShape shape, double z) {
  switch (shape) {
  case PsychometricShape::Gauss: {
    const double density = std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi);
    return {0.5 * std::erfc(-z / std::numbers::sqrt2), 0.5 * std::erfc(z / std::numbers::sqrt2),
            density, -z * density};
  }
  case PsychometricShape::Logistic: {
    const double cdf = 1.0 / (1.0 + std::exp(-z));
    const double complement = 1.0 / (1.0 + std::exp(z));
    const double density = cdf * complement;
    return {cdf, complement, density, density * (complement - cdf)};
  }
  case PsychometricShape::Weibull: {
    // Gumbel (complementary log-log) on log x: F = 1 - exp(-e^z).
    const double t = std::exp(z);
    if (!std::isfinite(t)) {
      return {1.0, 0.0, 0.0, 0.0};
    }
    const double complement = std::exp(-t);
    const double density = t * complement;
    return {-std::expm1(-t), complement, density, density * (1.0 - t)};
  }
  }
  return {0.0, 1.0, 0.0, 0.0};
}

// Standard quantile: F(z) = q, 0 < q < 1.
double standardQuantile(PsychometricShape shape, double q) {
  switch (shape) {
  case PsychometricShape::Gauss:
    return detail::boostCall("psychometric fit: Gauss quantile",
                             [&] { return -std::numbers::sqrt2 * boost::math::erfc_inv(2.0 * q); });
  case PsychometricShape::Logistic:
    return std::log(q) - std::log1p(-q);
  case PsychometricShape::Weibull:
    return std::log(-std::log1p(-q));
  }
  return 0.0;
}

struct Row {
  double level; // x as given
  double u;     // x, or log x for the Weibull (-inf at x = 0)
  double k, n;
};

struct Evaluation {
  double negLogLik = 0.0;
  Vec gradient{};
  Mat hessian{};
};

// Negative log-likelihood and (optionally) its analytic gradient and Hessian.
Evaluation evaluate(std::span<const Row> rows, PsychometricShape shape, const Vec& p,
                    bool derivatives) {
  Evaluation e;
  const double s = std::exp(p[LS]);
  const double a = 1.0 - p[G] - p[L];
  double logLik = 0.0;
  Vec grad{};
  Mat hess{};
  for (const Row& row : rows) {
    const double z = (row.u - p[M]) / s;
    const Standard st = standard(shape, z);
    const double psi = std::max(p[G] + a * st.cdf, probabilityFloor);
    const double miss = std::max(p[L] + a * st.complement, probabilityFloor); // 1 - psi
    const double k = row.k;
    const double wrong = row.n - row.k;
    if (k > 0) {
      logLik += k * std::log(psi);
    }
    if (wrong > 0) {
      logLik += wrong * std::log(miss);
    }
    if (!derivatives) {
      continue;
    }
    const double w1 = k / psi - wrong / miss;
    const double w2 = -k / (psi * psi) - wrong / (miss * miss);
    // Derivatives of F in (m, ls); zero where z is infinite (Weibull level 0).
    double fm = 0.0, fls = 0.0, fmm = 0.0, fmls = 0.0, flsls = 0.0;
    if (std::isfinite(z)) {
      fm = -st.density / s;
      fls = -st.density * z;
      fmm = st.densitySlope / (s * s);
      fmls = (st.densitySlope * z + st.density) / s;
      flsls = st.densitySlope * z * z + st.density * z;
    }
    const Vec d1 = {a * fm, a * fls, st.complement, -st.cdf};
    Mat d2{};
    d2[M][M] = a * fmm;
    d2[M][LS] = d2[LS][M] = a * fmls;
    d2[LS][LS] = a * flsls;
    d2[M][G] = d2[G][M] = -fm;
    d2[M][L] = d2[L][M] = -fm;
    d2[LS][G] = d2[G][LS] = -fls;
    d2[LS][L] = d2[L][LS] = -fls;
    for (std::size_t i = 0; i < 4; ++i) {
      grad[i] += w1 * d1[i];
      for (std::size_t j = 0; j < 4; ++j) {
        hess[i][j] += w2 * d1[i] * d1[j] + w1 * d2[i][j];
      }
    }
  }
  e.negLogLik = -logLik;
  for (std::size_t i = 0; i < 4; ++i) {
    e.gradient[i] = -grad[i];
    for (std::size_t j = 0; j < 4; ++j) {
      e.hessian[i][j] = -hess[i][j];
    }
  }
  return e;
}

struct Problem {
  std::vector<Row> rows;
  PsychometricShape shape = PsychometricShape::Gauss;
  std::array<bool, 4> free{true, true, false, false};
  Vec low{}, high{};
  double uMin = 0.0, uMax = 0.0; // informative (finite u) levels
  double trials = 0.0;
};

struct CoreResult {
  Vec p{};
  double negLogLik = 0.0;
  bool converged = false;
  int iterations = 0;
  std::string note;
};

// Nelder-Mead coordinates: m and ls directly (clamped, with a penalty outside the box so
// the simplex returns), guess and lapse as logits of their share of the allowed range.
struct Transform {
  const Problem& problem;
  Vec fixedValues;

  std::vector<double> toSearch(const Vec& p) const {
    std::vector<double> w = {p[M], p[LS]};
    for (std::size_t i : {G, L}) {
      if (problem.free[i]) {
        const double range = problem.high[i] - problem.low[i];
        const double share = std::clamp((p[i] - problem.low[i]) / range, 1e-3, 1.0 - 1e-3);
        w.push_back(logit(share));
      }
    }
    return w;
  }
  // The parameters of search point w, and the squared distance it lay outside the box.
  Vec fromSearch(std::span<const double> w, double& outside) const {
    Vec p = fixedValues;
    outside = 0.0;
    for (std::size_t i : {M, LS}) {
      const double clamped = std::clamp(w[i], problem.low[i], problem.high[i]);
      outside += (w[i] - clamped) * (w[i] - clamped);
      p[i] = clamped;
    }
    std::size_t next = 2;
    for (std::size_t i : {G, L}) {
      if (problem.free[i]) {
        p[i] = problem.low[i] + (problem.high[i] - problem.low[i]) * logistic(w[next++]);
      }
    }
    return p;
  }
};

CoreResult optimise(const Problem& problem, Vec start) {
  CoreResult result;
  const double spread = problem.uMax - problem.uMin;
  const Transform transform{problem, start};
  const auto objective = [&](std::span<const double> w) {
    double outside = 0.0;
    const Vec p = transform.fromSearch(w, outside);
    const double v = evaluate(problem.rows, problem.shape, p, false).negLogLik;
    return std::isfinite(v) ? v + outside : std::numeric_limits<double>::infinity();
  };
  std::vector<double> w = transform.toSearch(start);
  std::vector<double> step = {0.1 * spread, 0.5};
  step.resize(w.size(), 0.5);
  double best = objective(w);
  for (int restart = 0; restart < 6; ++restart) {
    const NelderMeadResult nm = nelderMead(objective, w, step);
    result.iterations += nm.iterations;
    const bool improved = nm.value < best - 1e-10 * (1.0 + std::abs(best));
    if (nm.value <= best) {
      w = nm.x;
      best = nm.value;
    }
    if (!improved && restart > 0) {
      break;
    }
  }
  double outside = 0.0;
  Vec p = transform.fromSearch(w, outside);

  // Projected Newton on (m, ls, g, l) with the analytic Hessian, from the simplex's best point.
  const auto point = [&](std::span<const double> x) {
    Vec q{};
    std::copy(x.begin(), x.end(), q.begin());
    const Evaluation at = evaluate(problem.rows, problem.shape, q, true);
    NewtonPoint out{at.negLogLik, std::vector<double>(at.gradient.begin(), at.gradient.end()),
                    Matrix(4)};
    for (std::size_t i = 0; i < 4; ++i) {
      out.hessian[i].assign(at.hessian[i].begin(), at.hessian[i].end());
    }
    return out;
  };
  const Box box{std::vector<double>(problem.low.begin(), problem.low.end()),
                std::vector<double>(problem.high.begin(), problem.high.end()),
                std::vector<bool>(problem.free.begin(), problem.free.end())};
  const BoundedNewtonResult newton =
      boundedNewton(point, std::vector<double>(p.begin(), p.end()), box);
  result.iterations += newton.iterations;
  std::copy(newton.x.begin(), newton.x.end(), p.begin());
  Evaluation e{newton.at.value, {}, {}};
  std::copy(newton.at.gradient.begin(), newton.at.gradient.end(), e.gradient.begin());
  for (std::size_t i = 0; i < 4; ++i) {
    std::copy(newton.at.hessian[i].begin(), newton.at.hessian[i].end(), e.hessian[i].begin());
  }
  const std::vector<std::size_t>& freeSet = newton.active;
  const bool positiveDefinite = newton.positiveDefinite;
  const bool smallStep = newton.smallStep;
  const double lastNewton = newton.lastStep;
  // A minimum must also be well determined: the Hessian on the free set, scaled to level
  // ranges, must have every eigenvalue above 1e-6 per trial. Flat optima (a step function,
  // or a function pushed beyond the data) fail this.
  bool wellDetermined = positiveDefinite;
  if (wellDetermined && !freeSet.empty()) {
    const std::size_t n = freeSet.size();
    Matrix scaled(n, std::vector<double>(n));
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < n; ++j) {
        const double di = freeSet[i] == M ? spread : 1.0;
        const double dj = freeSet[j] == M ? spread : 1.0;
        scaled[i][j] = e.hessian[freeSet[i]][freeSet[j]] * di * dj;
      }
      scaled[i][i] -= 1e-6 * problem.trials;
    }
    std::vector<double> rhs(n, 1.0);
    wellDetermined = choleskySolve(scaled, rhs);
  }
  if (!wellDetermined) {
    // Where the optimum is flat, see whether a steeper function fits at least as well: then
    // the supremum lies at sigma -> 0, which is reported as the bound it reaches.
    Vec steep = p;
    steep[LS] = problem.low[LS];
    const Evaluation se = evaluate(problem.rows, problem.shape, steep, true);
    if (se.negLogLik <= e.negLogLik + 1e-12 * (1.0 + std::abs(e.negLogLik))) {
      p = steep;
      e = se;
    }
  }
  result.p = p;
  result.negLogLik = e.negLogLik;
  const bool weibull = problem.shape == PsychometricShape::Weibull;
  const double logTolerance = 1e-6;
  if (p[LS] <= problem.low[LS] + logTolerance) {
    result.note = weibull
                      ? "beta reached its upper bound (1e6 / range of log levels): the data are "
                        "perfectly separable (a step fits them as well as any slope), so alpha "
                        "is not identified and beta is only a bound"
                      : "sigma reached its lower bound (1e-6 x level range): the data are "
                        "perfectly separable (a step fits them as well as any slope), so mu is "
                        "not identified and sigma is only a bound";
  } else if (p[LS] >= problem.high[LS] - logTolerance) {
    result.note =
        fmt::format("{} reached its {} bound: proportion correct does not rise with level",
                    weibull ? "beta" : "sigma", weibull ? "lower" : "upper");
  } else if (p[M] <= problem.low[M] + 1e-9 * (1.0 + std::abs(p[M])) ||
             p[M] >= problem.high[M] - 1e-9 * (1.0 + std::abs(p[M]))) {
    result.note = fmt::format("{} reached its bound (100 level ranges beyond the data): the "
                              "data do not locate the function",
                              weibull ? "alpha" : "mu");
  } else if (!smallStep || !wellDetermined || lastNewton > 1e-10) {
    result.note = "the optimiser stopped before the Hessian was positive definite at a "
                  "stationary point";
  }
  result.converged = result.note.empty();
  return result;
}

// The best grid points over (m, ls) across the data's range, and over guess and lapse
// where they are free (three values each), at most `count` of them, best first.
std::vector<Vec> gridStarts(const Problem& problem, const Vec& initial, std::size_t count) {
  const double spread = problem.uMax - problem.uMin;
  constexpr int mSteps = 41;
  constexpr int sSteps = 25;
  const double mLow = problem.uMin - 0.25 * spread;
  const double mHigh = problem.uMax + 0.25 * spread;
  const double sLow = std::log(1e-3 * spread);
  const double sHigh = std::log(10.0 * spread);
  const auto levels = [&](std::size_t i) {
    if (!problem.free[i]) {
      return std::vector<double>{initial[i]};
    }
    const double range = problem.high[i] - problem.low[i];
    return std::vector<double>{problem.low[i] + 0.05 * range, problem.low[i] + 0.3 * range,
                               problem.low[i] + 0.6 * range};
  };
  std::vector<std::pair<double, Vec>> scored;
  for (double g : levels(G)) {
    for (double l : levels(L)) {
      for (int i = 0; i < mSteps; ++i) {
        for (int j = 0; j < sSteps; ++j) {
          const Vec p = {mLow + (mHigh - mLow) * i / (mSteps - 1),
                         sLow + (sHigh - sLow) * j / (sSteps - 1), g, l};
          const double v = evaluate(problem.rows, problem.shape, p, false).negLogLik;
          if (std::isfinite(v)) {
            scored.emplace_back(v, p);
          }
        }
      }
    }
  }
  // Stable, so ties keep grid order and the result does not depend on the sort.
  std::stable_sort(scored.begin(), scored.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Vec> starts;
  for (const auto& [v, p] : scored) {
    if (starts.size() == count) {
      break;
    }
    // Skip near neighbours of a start already taken: they lead to the same optimum.
    bool distinct = true;
    for (const Vec& q : starts) {
      if (std::abs(q[M] - p[M]) <= 0.15 * spread && std::abs(q[LS] - p[LS]) <= 0.5 &&
          q[G] == p[G] && q[L] == p[L]) {
        distinct = false;
      }
    }
    if (distinct) {
      starts.push_back(p);
    }
  }
  if (starts.empty()) {
    starts.push_back(initial);
  }
  return starts;
}

double toU(PsychometricShape shape, double x) {
  return shape == PsychometricShape::Weibull ? std::log(x) : x;
}

// Public (mu, sigma) to internal (m, s).
std::pair<double, double> internalLocationScale(PsychometricShape shape, double mu, double sigma) {
  if (shape == PsychometricShape::Weibull) {
    if (!(mu > 0.0) || !(sigma > 0.0) || !std::isfinite(mu) || !std::isfinite(sigma)) {
      throw DomainError(fmt::format(
          "Weibull parameters must be positive and finite, got alpha {} and beta {}", mu, sigma));
    }
    return {std::log(mu), 1.0 / sigma};
  }
  if (!(sigma > 0.0) || !std::isfinite(sigma) || !std::isfinite(mu)) {
    throw DomainError(fmt::format(
        "psychometric sigma must be positive and finite and mu finite, got mu {} and sigma {}", mu,
        sigma));
  }
  return {mu, sigma};
}

void checkProportion(double p) {
  if (!(p > 0.0 && p < 1.0)) {
    throw DomainError(
        fmt::format("psychometric fit: threshold proportion must lie in (0, 1), got {}", p));
  }
}

} // namespace

std::vector<LevelCount> countTrials(std::span<const double> levels,
                                    std::span<const int> correct01) {
  if (levels.size() != correct01.size()) {
    throw DomainError(fmt::format("countTrials: {} levels but {} correct values", levels.size(),
                                  correct01.size()));
  }
  std::vector<LevelCount> counts;
  for (std::size_t i = 0; i < levels.size(); ++i) {
    if (!std::isfinite(levels[i])) {
      throw DomainError(fmt::format("countTrials: trial {}: level is not finite", i + 1));
    }
    if (correct01[i] != 0 && correct01[i] != 1) {
      throw DomainError(fmt::format("countTrials: trial {}: correct must be 0 or 1, got {}", i + 1,
                                    correct01[i]));
    }
    counts.push_back({levels[i], static_cast<std::size_t>(correct01[i]), 1});
  }
  std::sort(counts.begin(), counts.end(),
            [](const LevelCount& a, const LevelCount& b) { return a.level < b.level; });
  std::vector<LevelCount> merged;
  for (const LevelCount& c : counts) {
    if (!merged.empty() && merged.back().level == c.level) {
      merged.back().correct += c.correct;
      merged.back().total += c.total;
    } else {
      merged.push_back(c);
    }
  }
  return merged;
}

double psychometricValue(PsychometricShape shape, double x, double mu, double sigma, double guess,
                         double lapse) {
  const auto [m, s] = internalLocationScale(shape, mu, sigma);
  if (shape == PsychometricShape::Weibull && x <= 0.0) {
    return guess;
  }
  return guess + (1.0 - guess - lapse) * standard(shape, (toU(shape, x) - m) / s).cdf;
}

double psychometricSlope(PsychometricShape shape, double x, double mu, double sigma, double guess,
                         double lapse) {
  const auto [m, s] = internalLocationScale(shape, mu, sigma);
  if (shape == PsychometricShape::Weibull) {
    if (x <= 0.0) {
      // d/dx of 1 - exp(-(x/alpha)^beta) at 0: infinite for beta < 1, 1/alpha at 1, else 0.
      const double a0 = (1.0 - guess - lapse);
      return sigma < 1.0 ? std::numeric_limits<double>::infinity() : (sigma == 1.0 ? a0 / mu : 0.0);
    }
    return (1.0 - guess - lapse) * standard(shape, (std::log(x) - m) / s).density / (s * x);
  }
  return (1.0 - guess - lapse) * standard(shape, (x - m) / s).density / s;
}

double psychometricThreshold(PsychometricShape shape, double p, double mu, double sigma,
                             double guess, double lapse) {
  checkProportion(p);
  if (!(p > guess && p < 1.0 - lapse)) {
    throw DomainError(fmt::format("threshold proportion {} is unreachable: psi spans ({}, {}) "
                                  "with guess {} and lapse {}",
                                  p, guess, 1.0 - lapse, guess, lapse));
  }
  const auto [m, s] = internalLocationScale(shape, mu, sigma);
  const double q = (p - guess) / (1.0 - guess - lapse);
  const double u = m + s * standardQuantile(shape, q);
  return shape == PsychometricShape::Weibull ? std::exp(u) : u;
}

double psychometricLogLikelihood(std::span<const LevelCount> data, PsychometricShape shape,
                                 double mu, double sigma, double guess, double lapse) {
  const auto [m, s] = internalLocationScale(shape, mu, sigma);
  std::vector<Row> rows;
  for (const LevelCount& c : data) {
    const double u = shape == PsychometricShape::Weibull && c.level <= 0.0
                         ? -std::numeric_limits<double>::infinity()
                         : toU(shape, c.level);
    rows.push_back({c.level, u, static_cast<double>(c.correct), static_cast<double>(c.total)});
  }
  return -evaluate(rows, shape, {m, std::log(s), guess, lapse}, false).negLogLik;
}

PsychometricFit fitPsychometric(std::span<const LevelCount> data,
                                const PsychometricOptions& options) {
  const PsychometricShape shape = options.shape;
  const bool weibull = shape == PsychometricShape::Weibull;
  // Options first: they do not depend on the data.
  if (!(options.guess >= 0.0 && options.guess < 1.0)) {
    throw DomainError(
        fmt::format("psychometric fit: guess rate must lie in [0, 1), got {}", options.guess));
  }
  if (!(options.lapse >= 0.0 && options.lapse < 1.0)) {
    throw DomainError(
        fmt::format("psychometric fit: lapse rate must lie in [0, 1), got {}", options.lapse));
  }
  if (options.lapseFree && !(options.lapseMax > 0.0 && options.lapseMax < 1.0)) {
    throw DomainError(
        fmt::format("psychometric fit: lapseMax must lie in (0, 1) for a free lapse, got {}",
                    options.lapseMax));
  }
  const double lapseUpper = options.lapseFree ? options.lapseMax : options.lapse;
  if (!options.guessFree && options.guess + lapseUpper >= 1.0) {
    throw DomainError(fmt::format("psychometric fit: guess {} + {} {} must be below 1",
                                  options.guess, options.lapseFree ? "lapseMax" : "lapse",
                                  lapseUpper));
  }
  if (options.guessFree && lapseUpper + guessMargin >= 1.0) {
    throw DomainError(fmt::format("psychometric fit: {} {} leaves no room for a free guess rate",
                                  options.lapseFree ? "lapseMax" : "lapse", lapseUpper));
  }
  checkProportion(options.thresholdProportion);
  if (!options.guessFree && !options.lapseFree) {
    // Fixed asymptotes: an unreachable threshold is known before fitting.
    if (!(options.thresholdProportion > options.guess &&
          options.thresholdProportion < 1.0 - options.lapse)) {
      throw DomainError(fmt::format("threshold proportion {} is unreachable: psi spans ({}, {}) "
                                    "with guess {} and lapse {}",
                                    options.thresholdProportion, options.guess, 1.0 - options.lapse,
                                    options.guess, options.lapse));
    }
  }
  if (!(options.ciLevel > 0.0 && options.ciLevel < 1.0)) {
    throw DomainError(
        fmt::format("psychometric fit: ciLevel must lie in (0, 1), got {}", options.ciLevel));
  }
  if (options.bootstrapSamples == 1) {
    throw DomainError("psychometric fit: bootstrapSamples must be 0 or at least 2, got 1");
  }

  // Data: validated, merged per distinct level and sorted, so row order cannot matter.
  if (data.empty()) {
    throw DomainError("psychometric fit: no data");
  }
  std::vector<LevelCount> counts(data.begin(), data.end());
  for (std::size_t i = 0; i < counts.size(); ++i) {
    const LevelCount& c = counts[i];
    if (!std::isfinite(c.level)) {
      throw DomainError(fmt::format("psychometric fit: row {}: level is not finite", i + 1));
    }
    if (c.total == 0) {
      throw DomainError(
          fmt::format("psychometric fit: level {} (row {}): total is 0", c.level, i + 1));
    }
    if (c.correct > c.total) {
      throw DomainError(fmt::format("psychometric fit: level {} (row {}): {} correct of {} trials",
                                    c.level, i + 1, c.correct, c.total));
    }
    if (weibull && c.level < 0.0) {
      throw DomainError(fmt::format(
          "psychometric fit: level {} (row {}) is negative; the Weibull needs levels >= 0", c.level,
          i + 1));
    }
  }
  std::sort(counts.begin(), counts.end(),
            [](const LevelCount& a, const LevelCount& b) { return a.level < b.level; });
  Problem problem;
  problem.shape = shape;
  std::size_t trials = 0;
  for (const LevelCount& c : counts) {
    trials += c.total;
    if (!problem.rows.empty() && problem.rows.back().level == c.level) {
      problem.rows.back().k += static_cast<double>(c.correct);
      problem.rows.back().n += static_cast<double>(c.total);
      continue;
    }
    const double u =
        weibull && c.level == 0.0 ? -std::numeric_limits<double>::infinity() : toU(shape, c.level);
    problem.rows.push_back(
        {c.level, u, static_cast<double>(c.correct), static_cast<double>(c.total)});
  }
  std::size_t informative = 0;
  problem.uMin = std::numeric_limits<double>::infinity();
  problem.uMax = -std::numeric_limits<double>::infinity();
  for (const Row& row : problem.rows) {
    if (std::isfinite(row.u)) {
      ++informative;
      problem.uMin = std::min(problem.uMin, row.u);
      problem.uMax = std::max(problem.uMax, row.u);
    }
  }
  if (informative < 2) {
    throw DomainError(
        weibull ? fmt::format("psychometric fit: fewer than two distinct positive levels, so "
                              "the Weibull's alpha and beta are not identifiable")
                : fmt::format("psychometric fit: all trials are at one level ({}), so sigma is "
                              "not identifiable; need at least two distinct levels",
                              problem.rows.front().level));
  }
  const double spread = problem.uMax - problem.uMin;
  problem.trials = static_cast<double>(trials);
  problem.free = {true, true, options.guessFree, options.lapseFree};
  problem.low = {problem.uMin - muRangeFactor * spread, std::log(sigmaLowFactor * spread), 0.0,
                 0.0};
  problem.high = {problem.uMax + muRangeFactor * spread, std::log(sigmaHighFactor * spread),
                  1.0 - lapseUpper - guessMargin, lapseUpper};
  if (!options.guessFree) {
    problem.low[G] = problem.high[G] = options.guess;
  }
  if (!options.lapseFree) {
    problem.low[L] = problem.high[L] = options.lapse;
  }

  Vec start = {0.0, 0.0, std::clamp(options.guess, problem.low[G], problem.high[G]),
               std::clamp(options.lapse, problem.low[L], problem.high[L])};
  if (options.start) {
    if (weibull && !(options.start->mu > 0.0 && std::isfinite(options.start->mu))) {
      throw DomainError(fmt::format(
          "psychometric fit: start alpha must be positive and finite, got {}", options.start->mu));
    }
    if (!(options.start->sigma > 0.0 && std::isfinite(options.start->sigma)) ||
        !std::isfinite(options.start->mu)) {
      throw DomainError(fmt::format("psychometric fit: start sigma must be positive and finite "
                                    "and mu finite, got mu {} and sigma {}",
                                    options.start->mu, options.start->sigma));
    }
    const auto [m, s] = internalLocationScale(shape, options.start->mu, options.start->sigma);
    start[M] = std::clamp(m, problem.low[M], problem.high[M]);
    start[LS] = std::clamp(std::log(s), problem.low[LS], problem.high[LS]);
  }
  // Without a given start, the optimiser runs from the three best distinct grid points and
  // keeps the best optimum: with a free guess and lapse the likelihood can have several.
  CoreResult core;
  if (options.start) {
    core = optimise(problem, start);
  } else {
    bool first = true;
    int iterations = 0;
    for (const Vec& gridPoint : gridStarts(problem, start, 3)) {
      CoreResult candidate = optimise(problem, gridPoint);
      iterations += candidate.iterations;
      if (first || candidate.negLogLik < core.negLogLik) {
        core = std::move(candidate);
        first = false;
      }
    }
    core.iterations = iterations;
  }

  const auto publish = [&](const Vec& p, double& mu, double& sigma) {
    mu = weibull ? std::exp(p[M]) : p[M];
    sigma = weibull ? std::exp(-p[LS]) : std::exp(p[LS]);
  };
  PsychometricFit fit;
  publish(core.p, fit.mu, fit.sigma);
  fit.guess = core.p[G];
  fit.lapse = core.p[L];
  const double wanted = options.thresholdProportion;
  if (wanted > fit.guess && wanted < 1.0 - fit.lapse) {
    fit.threshold = psychometricThreshold(shape, wanted, fit.mu, fit.sigma, fit.guess, fit.lapse);
    fit.slopeAtThreshold =
        psychometricSlope(shape, *fit.threshold, fit.mu, fit.sigma, fit.guess, fit.lapse);
  }
  fit.logLikelihood = -core.negLogLik;
  // The saturated model's log-likelihood: each level's own proportion.
  const auto saturatedLogLik = [](const std::vector<Row>& rows) {
    double saturated = 0.0;
    for (const Row& row : rows) {
      if (row.k > 0) {
        saturated += row.k * std::log(row.k / row.n);
      }
      if (row.n - row.k > 0) {
        saturated += (row.n - row.k) * std::log((row.n - row.k) / row.n);
      }
    }
    return saturated;
  };
  fit.deviance = std::max(0.0, 2.0 * (saturatedLogLik(problem.rows) - fit.logLikelihood));
  const double freeParameters =
      2.0 + (options.guessFree ? 1.0 : 0.0) + (options.lapseFree ? 1.0 : 0.0);
  fit.devianceDf = static_cast<double>(problem.rows.size()) - freeParameters;
  if (fit.devianceDf >= 1.0) {
    fit.devianceChiSquareP = chiSquaredUpperP(std::max(0.0, fit.deviance), fit.devianceDf);
  }
  fit.trials = trials;
  fit.converged = core.converged;
  fit.iterations = core.iterations;
  fit.note = core.note;
  if (!fit.threshold) {
    // Only a free guess or lapse gets here: fixed asymptotes were checked before fitting.
    const std::string why =
        fmt::format("no threshold: the fitted psi spans ({:.6g}, {:.6g}), which excludes {:.6g}",
                    fit.guess, 1.0 - fit.lapse, wanted);
    fit.note = fit.note.empty() ? why : fit.note + "; " + why;
  }

  if (options.bootstrapSamples > 0 && !fit.converged) {
    // Resamples drawn from a fit pinned at a bound land on the same bound: their percentile
    // interval has zero width, which would read as certainty where there is none.
    const std::string why = "no bootstrap intervals: the fit did not converge, so resampling "
                            "from it only repeats the bound";
    fit.note = fit.note.empty() ? why : fit.note + "; " + why;
  } else if (options.bootstrapSamples > 0) {
    std::vector<double> fitted;
    for (const Row& row : problem.rows) {
      fitted.push_back(
          psychometricValue(shape, row.level, fit.mu, fit.sigma, fit.guess, fit.lapse));
    }
    Random random(options.bootstrapSeed);
    std::vector<double> mus, sigmas, thresholds;
    std::size_t worseFits = 0; // samples whose deviance is at least the observed one
    Problem resample = problem;
    for (std::size_t b = 0; b < options.bootstrapSamples; ++b) {
      for (std::size_t i = 0; i < resample.rows.size(); ++i) {
        std::size_t k = 0;
        const auto n = static_cast<std::size_t>(resample.rows[i].n);
        for (std::size_t t = 0; t < n; ++t) {
          k += random.chance(fitted[i]) ? 1 : 0;
        }
        resample.rows[i].k = static_cast<double>(k);
      }
      const CoreResult r = optimise(resample, core.p);
      const double deviance = std::max(0.0, 2.0 * (saturatedLogLik(resample.rows) + r.negLogLik));
      worseFits += deviance >= fit.deviance ? 1 : 0;
      double mu = 0.0, sigma = 0.0;
      publish(r.p, mu, sigma);
      mus.push_back(mu);
      sigmas.push_back(sigma);
      const double p = options.thresholdProportion;
      if (p > r.p[G] && p < 1.0 - r.p[L]) {
        thresholds.push_back(psychometricThreshold(shape, p, mu, sigma, r.p[G], r.p[L]));
      } else {
        ++fit.bootstrapDropped;
      }
    }
    fit.devianceBootstrapP =
        static_cast<double>(worseFits + 1) / static_cast<double>(options.bootstrapSamples + 1);
    const double tail = 0.5 * (1.0 - options.ciLevel);
    fit.muCi = Interval{quantileType7(mus, tail), quantileType7(mus, 1.0 - tail)};
    fit.sigmaCi = Interval{quantileType7(sigmas, tail), quantileType7(sigmas, 1.0 - tail)};
    if (thresholds.size() >= 2) {
      fit.thresholdCi =
          Interval{quantileType7(thresholds, tail), quantileType7(thresholds, 1.0 - tail)};
    }
  }
  return fit;
}

} // namespace depthcue::analysis
