#include "depthcue/analysis/distributions.hpp"
#include "depthcue/analysis/psychometric.hpp"
#include "depthcue/core/error.hpp"

#include <algorithm>
#include <boost/math/tools/minima.hpp>
#include <cmath>
#include <fmt/format.h>
#include <map>

namespace depthcue::analysis {

namespace {

constexpr const char* kTest = "psychometric comparison";
// Brent's precision in bits; Boost takes at most half the mantissa (26), about 3e-8 relative
// to |x|, so the searches on the level axis run on coordinates centred on the levels (at
// 1e6 + x they would otherwise lose a hundredth).
constexpr int kBits = 26;
constexpr std::uintmax_t kIterations = 500;

// argmin of f on [low, high] by Brent's method; returns the minimum's value.
template <typename F>
std::pair<double, double> brent(F&& f, double low, double high) {
  std::uintmax_t iterations = kIterations;
  return boost::math::tools::brent_find_minima(f, low, high, kBits, iterations);
}

bool isWeibull(const PsychometricOptions& o) {
  return o.shape == PsychometricShape::Weibull;
}

// mu of the function with threshold T and spread sigma: T − sigma c for the Gauss and the
// logistic (c the threshold of mu = 0, sigma = 1), T / c(beta) for the Weibull (c the
// threshold of alpha = 1).
double muFor(const PsychometricOptions& o, double threshold, double sigma) {
  const double p = o.thresholdProportion;
  if (isWeibull(o)) {
    return threshold / psychometricThreshold(o.shape, p, 1.0, sigma, o.guess, o.lapse);
  }
  return threshold - sigma * psychometricThreshold(o.shape, p, 0.0, 1.0, o.guess, o.lapse);
}

LikelihoodRatioTest lrTest(double separate, double constrained, double df) {
  LikelihoodRatioTest t;
  t.chiSquare = std::max(0.0, 2.0 * (separate - constrained));
  t.df = df;
  t.p = chiSquaredUpperP(t.chiSquare, df);
  return t;
}

} // namespace

PsychometricComparison comparePsychometric(std::span<const std::vector<LevelCount>> groups,
                                           const PsychometricOptions& options) {
  if (groups.size() < 2) {
    throw DomainError(fmt::format("{}: needs at least two groups, got {}", kTest, groups.size()));
  }
  if (options.guessFree || options.lapseFree) {
    throw DomainError(fmt::format("{}: the guess and lapse rates must be fixed (the tests "
                                  "compare thresholds and slopes at the same asymptotes)",
                                  kTest));
  }
  PsychometricOptions plain = options;
  plain.bootstrapSamples = 0;
  std::vector<PsychometricFit> fits;
  double lowLevel = INFINITY, highLevel = -INFINITY;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    PsychometricFit fit;
    try {
      fit = fitPsychometric(groups[g], plain);
    } catch (const DomainError& e) {
      throw DomainError(fmt::format("{}: group {}: {}", kTest, g + 1, e.what()));
    }
    if (!fit.converged || !fit.threshold) {
      throw DomainError(fmt::format("{}: group {}: its own fit did not converge ({}), so the "
                                    "tests have no separate model to compare with",
                                    kTest, g + 1, fit.note.empty() ? "no threshold" : fit.note));
    }
    fits.push_back(fit);
    for (const LevelCount& c : groups[g]) {
      lowLevel = std::min(lowLevel, c.level);
      highLevel = std::max(highLevel, c.level);
    }
  }
  const bool weibull = isWeibull(options);
  // The level axis the shapes are located on: log x for the Weibull.
  const auto axis = [&](double x) { return weibull ? std::log(x) : x; };
  const auto fromAxis = [&](double a) { return weibull ? std::exp(a) : a; };
  const double spread = axis(highLevel) - axis(lowLevel);
  const auto logLik = [&](std::size_t g, double mu, double sigma) {
    return psychometricLogLikelihood(groups[g], options.shape, mu, sigma, options.guess,
                                     options.lapse);
  };

  PsychometricComparison out;
  for (const PsychometricFit& f : fits) {
    out.logLikSeparate += f.logLikelihood;
  }

  // Equal threshold: T outside (on the level axis), each log sigma_g inside.
  double tLow = INFINITY, tHigh = -INFINITY;
  for (const PsychometricFit& f : fits) {
    tLow = std::min(tLow, axis(*f.threshold));
    tHigh = std::max(tHigh, axis(*f.threshold));
  }
  const double centre = 0.5 * (axis(highLevel) + axis(lowLevel));
  const auto profileThreshold = [&](double tCentred) {
    const double threshold = fromAxis(tCentred + centre);
    double total = 0.0;
    for (std::size_t g = 0; g < groups.size(); ++g) {
      const double logSigma = std::log(fits[g].sigma);
      const auto negative = [&](double ls) {
        const double sigma = std::exp(ls);
        return -logLik(g, muFor(options, threshold, sigma), sigma);
      };
      total += brent(negative, logSigma - 12.0, logSigma + 12.0).second;
    }
    return total;
  };
  const auto [bestT, negativeT] =
      brent(profileThreshold, tLow - spread - centre, tHigh + spread - centre);
  out.commonThreshold = fromAxis(bestT + centre);
  out.logLikEqualThreshold = -negativeT;

  // Equal slope: log sigma outside, each mu_g (on the level axis) inside.
  double sLow = INFINITY, sHigh = -INFINITY;
  for (const PsychometricFit& f : fits) {
    sLow = std::min(sLow, std::log(f.sigma));
    sHigh = std::max(sHigh, std::log(f.sigma));
  }
  const auto profileSigma = [&](double logSigma) {
    const double sigma = std::exp(logSigma);
    double total = 0.0;
    for (std::size_t g = 0; g < groups.size(); ++g) {
      const auto negative = [&](double muCentred) {
        return -logLik(g, fromAxis(muCentred + centre), sigma);
      };
      total += brent(negative, -2.5 * spread, 2.5 * spread).second;
    }
    return total;
  };
  const auto [bestS, negativeS] = brent(profileSigma, sLow - 3.0, sHigh + 3.0);
  out.commonSigma = std::exp(bestS);
  out.logLikEqualSlope = -negativeS;

  // Identical: the pooled counts' own fit.
  std::map<double, LevelCount> pooled;
  for (const auto& group : groups) {
    for (const LevelCount& c : group) {
      LevelCount& p = pooled[c.level];
      p.level = c.level;
      p.correct += c.correct;
      p.total += c.total;
    }
  }
  std::vector<LevelCount> all;
  for (const auto& [level, count] : pooled) {
    all.push_back(count);
  }
  out.logLikIdentical = fitPsychometric(all, plain).logLikelihood;

  const auto k = static_cast<double>(groups.size());
  out.equalThreshold = lrTest(out.logLikSeparate, out.logLikEqualThreshold, k - 1.0);
  out.equalSlope = lrTest(out.logLikSeparate, out.logLikEqualSlope, k - 1.0);
  out.identical = lrTest(out.logLikSeparate, out.logLikIdentical, 2.0 * (k - 1.0));
  return out;
}

} // namespace depthcue::analysis
