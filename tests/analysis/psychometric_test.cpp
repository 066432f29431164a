#include "depthcue/analysis/optimize.hpp"
#include "depthcue/analysis/psychometric.hpp"
#include "depthcue/core/error.hpp"
#include "depthcue/core/random.hpp"
#include "message_of.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

using namespace depthcue::analysis;
using depthcue::DomainError;

namespace {

// The test's own model, written from the formulas (not from the implementation).
double testF(PsychometricShape shape, double x, double mu, double sigma) {
  switch (shape) {
  case PsychometricShape::Gauss:
    return 0.5 * std::erfc(-(x - mu) / (sigma * std::sqrt(2.0)));
  case PsychometricShape::Logistic:
    return 1.0 / (1.0 + std::exp(-(x - mu) / sigma));
  case PsychometricShape::Weibull:
    return x <= 0.0 ? 0.0 : 1.0 - std::exp(-std::pow(x / mu, sigma));
  }
  return 0.0;
}

double testPsi(PsychometricShape shape, double x, double mu, double sigma, double guess,
               double lapse) {
  return guess + (1.0 - guess - lapse) * testF(shape, x, mu, sigma);
}

double testLogLik(const std::vector<LevelCount>& data, PsychometricShape shape, double mu,
                  double sigma, double guess, double lapse) {
  double sum = 0.0;
  for (const LevelCount& c : data) {
    const double psi = testPsi(shape, c.level, mu, sigma, guess, lapse);
    const auto k = static_cast<double>(c.correct);
    const auto n = static_cast<double>(c.total);
    if (k > 0) {
      sum += k * std::log(psi);
    }
    if (n - k > 0) {
      sum += (n - k) * std::log(1.0 - psi);
    }
  }
  return sum;
}

// Counts exactly at their expectation (rounded) under the true function.
std::vector<LevelCount> expectedCounts(PsychometricShape shape, const std::vector<double>& levels,
                                       std::size_t n, double mu, double sigma, double guess,
                                       double lapse) {
  std::vector<LevelCount> data;
  for (double x : levels) {
    const double psi = testPsi(shape, x, mu, sigma, guess, lapse);
    data.push_back({x, static_cast<std::size_t>(std::lround(static_cast<double>(n) * psi)), n});
  }
  return data;
}

double relative(double a, double b) {
  return std::abs(a - b) / std::abs(b);
}

template <typename F>
void requireDomainError(F&& f, const std::string& message) {
  CHECK(depthcue::test::messageOf<DomainError>(std::forward<F>(f)) == message);
}

const std::vector<LevelCount> smallData = {
    {1.0, 6, 10}, {2.0, 7, 12}, {3.0, 8, 10}, {4.0, 11, 12}, {5.0, 9, 10}};

constexpr PsychometricShape kShapes[] = {PsychometricShape::Gauss, PsychometricShape::Logistic,
                                         PsychometricShape::Weibull};

// The default options with `shape`.
PsychometricOptions optionsOf(PsychometricShape shape) {
  PsychometricOptions options;
  options.shape = shape;
  return options;
}

} // namespace

TEST_CASE("Nelder-Mead finds the minimum of Rosenbrock's function") {
  const auto rosenbrock = [](std::span<const double> x) {
    return 100.0 * (x[1] - x[0] * x[0]) * (x[1] - x[0] * x[0]) + (1.0 - x[0]) * (1.0 - x[0]);
  };
  const std::vector<double> step = {0.5, 0.5};
  const NelderMeadResult r = nelderMead(rosenbrock, {-1.2, 1.0}, step);
  CHECK(r.converged);
  CHECK(std::abs(r.x[0] - 1.0) < 1e-6);
  CHECK(std::abs(r.x[1] - 1.0) < 1e-6);
  // A step list that does not match the start is a caller's mistake, named in every build.
  const std::vector<double> oneStep = {0.5};
  CHECK_THROWS_WITH(nelderMead(rosenbrock, {-1.2, 1.0}, oneStep),
                    "nelderMead: give one step per coordinate of the start");
}

TEST_CASE("Fits of exactly expected counts recover the true parameters of every shape") {
  struct Case {
    PsychometricShape shape;
    double mu, sigma;
    std::vector<double> levels;
  };
  const std::vector<Case> cases = {
      {PsychometricShape::Gauss, 2.0, 0.8, {0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0}},
      {PsychometricShape::Logistic, -1.0, 0.3, {-2.0, -1.6, -1.2, -0.8, -0.4, 0.0}},
      {PsychometricShape::Weibull, 2.0, 3.0, {0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0}}};
  for (const Case& c : cases) {
    PsychometricOptions options;
    options.shape = c.shape;
    SECTION("1000 trials per level") {
      const auto data = expectedCounts(c.shape, c.levels, 1000, c.mu, c.sigma, 0.5, 0.0);
      const PsychometricFit fit = fitPsychometric(data, options);
      CHECK(fit.converged);
      CHECK(fit.note.empty());
      CHECK(std::abs(fit.mu - c.mu) < 0.01 * std::max(1.0, std::abs(c.mu)));
      CHECK(relative(fit.sigma, c.sigma) < 0.02);
      CHECK(fit.trials == 1000 * c.levels.size());
    }
    SECTION("a million trials per level") {
      const auto data = expectedCounts(c.shape, c.levels, 1000000, c.mu, c.sigma, 0.5, 0.0);
      const PsychometricFit fit = fitPsychometric(data, options);
      CHECK(fit.converged);
      CHECK(std::abs(fit.mu - c.mu) < 1e-4 * std::max(1.0, std::abs(c.mu)));
      CHECK(relative(fit.sigma, c.sigma) < 2e-4);
    }
  }
}

TEST_CASE("A free guess rate and a free lapse rate are recovered from expected counts") {
  const std::vector<double> levels = {0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0};
  const auto data =
      expectedCounts(PsychometricShape::Logistic, levels, 1000000, 4.0, 1.2, 0.2, 0.04);
  PsychometricOptions options;
  options.shape = PsychometricShape::Logistic;
  options.guessFree = true;
  options.lapseFree = true;
  options.lapseMax = 0.1;
  const PsychometricFit fit = fitPsychometric(data, options);
  CHECK(fit.converged);
  CHECK(std::abs(fit.guess - 0.2) < 1e-3);
  CHECK(std::abs(fit.lapse - 0.04) < 1e-3);
  CHECK(std::abs(fit.mu - 4.0) < 1e-2);
  CHECK(relative(fit.sigma, 1.2) < 1e-2);
}

TEST_CASE("The MLE of a small data set matches a brute-force grid search") {
  for (const PsychometricShape shape : kShapes) {
    // Zooming grid: 201 x 201 points over a box, then a box ten times smaller around the
    // best point, six times; it needs no derivatives and no starting point.
    double muLow = 0.2, muHigh = 8.0, sigmaLow = 0.05, sigmaHigh = 8.0;
    double bestMu = 0.0, bestSigma = 0.0;
    for (int round = 0; round < 7; ++round) {
      double best = -std::numeric_limits<double>::infinity();
      for (int i = 0; i <= 200; ++i) {
        for (int j = 0; j <= 200; ++j) {
          const double mu = muLow + (muHigh - muLow) * i / 200.0;
          const double sigma = sigmaLow + (sigmaHigh - sigmaLow) * j / 200.0;
          const double ll = testLogLik(smallData, shape, mu, sigma, 0.5, 0.0);
          if (ll > best) {
            best = ll;
            bestMu = mu;
            bestSigma = sigma;
          }
        }
      }
      const double muHalf = (muHigh - muLow) / 20.0;
      const double sigmaHalf = (sigmaHigh - sigmaLow) / 20.0;
      muLow = bestMu - muHalf;
      muHigh = bestMu + muHalf;
      sigmaLow = std::max(1e-6, bestSigma - sigmaHalf);
      sigmaHigh = bestSigma + sigmaHalf;
    }
    PsychometricOptions options;
    options.shape = shape;
    const PsychometricFit fit = fitPsychometric(smallData, options);
    INFO("shape " << static_cast<int>(shape) << " grid mu " << bestMu << " sigma " << bestSigma);
    CHECK(fit.converged);
    CHECK(relative(fit.mu, bestMu) < 1e-6);
    CHECK(relative(fit.sigma, bestSigma) < 1e-6);
    CHECK(relative(fit.logLikelihood, testLogLik(smallData, shape, fit.mu, fit.sigma, 0.5, 0.0)) <
          1e-12);
    // Deviance against the saturated model, written out here.
    double saturated = 0.0;
    for (const LevelCount& c : smallData) {
      const double p = static_cast<double>(c.correct) / static_cast<double>(c.total);
      saturated += static_cast<double>(c.correct) * std::log(p) +
                   static_cast<double>(c.total - c.correct) * std::log(1.0 - p);
    }
    CHECK(std::abs(fit.deviance - 2.0 * (saturated - fit.logLikelihood)) < 1e-10);
    CHECK(fit.deviance > 0.0);
  }
}

TEST_CASE("The log-likelihood gradient vanishes at the optimum by finite differences") {
  for (const PsychometricShape shape : kShapes) {
    PsychometricOptions options = optionsOf(shape);
    const PsychometricFit fit = fitPsychometric(smallData, options);
    const auto ll = [&](double mu, double sigma) {
      return testLogLik(smallData, shape, mu, sigma, 0.5, 0.0);
    };
    const double h = 1e-5;
    const auto gradient = [&](double mu, double sigma) {
      return std::array<double, 2>{
          (ll(mu + h * mu, sigma) - ll(mu - h * mu, sigma)) / (2.0 * h * mu),
          (ll(mu, sigma + h * sigma) - ll(mu, sigma - h * sigma)) / (2.0 * h * sigma)};
    };
    const auto atOptimum = gradient(fit.mu, fit.sigma);
    CHECK(std::abs(atOptimum[0]) < 1e-6);
    CHECK(std::abs(atOptimum[1]) < 1e-6);
    // The same check one part in 1e4 away from the optimum sees a clear slope.
    const auto nearby = gradient(fit.mu * (1.0 + 1e-4), fit.sigma);
    CHECK(std::abs(nearby[0]) > 1e-4);
  }
}

TEST_CASE("Perturbed starting points and shuffled data give the same optimum to 1e-8") {
  for (const PsychometricShape shape : kShapes) {
    PsychometricOptions options = optionsOf(shape);
    const PsychometricFit reference = fitPsychometric(smallData, options);
    REQUIRE(reference.converged);
    const std::vector<PsychometricStart> starts = {
        {0.5, 0.2}, {7.0, 5.0}, {3.0, 0.05}, {1.0, 20.0}, {reference.mu * 1.01, reference.sigma}};
    for (const PsychometricStart& start : starts) {
      options.start = start;
      const PsychometricFit fit = fitPsychometric(smallData, options);
      INFO("start " << start.mu << ", " << start.sigma);
      CHECK(fit.converged);
      CHECK(relative(fit.mu, reference.mu) < 1e-8);
      CHECK(relative(fit.sigma, reference.sigma) < 1e-8);
    }
    options.start.reset();
    std::vector<LevelCount> shuffled = smallData;
    std::reverse(shuffled.begin(), shuffled.end());
    std::swap(shuffled[1], shuffled[3]);
    const PsychometricFit fit = fitPsychometric(shuffled, options);
    CHECK(relative(fit.mu, reference.mu) < 1e-8);
    CHECK(relative(fit.sigma, reference.sigma) < 1e-8);
  }
}

TEST_CASE("Trial-level rows give the same fit as their counts") {
  std::vector<double> levels;
  std::vector<int> correct;
  // Interleaved in a scrambled order: level i has smallData[i].correct ones.
  for (std::size_t t = 0; t < 12; ++t) {
    for (std::size_t i = smallData.size(); i-- > 0;) {
      if (t < smallData[i].total) {
        levels.push_back(smallData[i].level);
        correct.push_back(t < smallData[i].correct ? 1 : 0);
      }
    }
  }
  const std::vector<LevelCount> counts = countTrials(levels, correct);
  REQUIRE(counts.size() == smallData.size());
  for (std::size_t i = 0; i < counts.size(); ++i) {
    CHECK(counts[i].level == smallData[i].level);
    CHECK(counts[i].correct == smallData[i].correct);
    CHECK(counts[i].total == smallData[i].total);
  }
  const PsychometricFit a = fitPsychometric(counts, {});
  const PsychometricFit b = fitPsychometric(smallData, {});
  CHECK(a.mu == b.mu);
  CHECK(a.sigma == b.sigma);
  CHECK(a.trials == 54);
}

TEST_CASE("Thresholds and slopes match the closed forms of the Gauss, logistic and Weibull") {
  const double mu = 1.7, sigma = 0.6;
  SECTION("75 % with guess 0.5 and no lapse sits at mu") {
    CHECK(psychometricThreshold(PsychometricShape::Gauss, 0.75, mu, sigma, 0.5, 0.0) ==
          Approx(mu).epsilon(1e-14));
    CHECK(psychometricSlope(PsychometricShape::Gauss, mu, mu, sigma, 0.5, 0.0) ==
          Approx(0.5 / (sigma * std::sqrt(2.0 * std::numbers::pi))).epsilon(1e-14));
    CHECK(psychometricThreshold(PsychometricShape::Logistic, 0.75, mu, sigma, 0.5, 0.0) ==
          Approx(mu).epsilon(1e-14));
    CHECK(psychometricSlope(PsychometricShape::Logistic, mu, mu, sigma, 0.5, 0.0) ==
          Approx(0.5 * 0.25 / sigma).epsilon(1e-14));
  }
  SECTION("other proportions with a lapse") {
    const double guess = 0.5, lapse = 0.02, a = 1.0 - guess - lapse;
    // Gauss: Phi(1) = 0.841344746068542948585 puts the threshold at mu + sigma.
    const double phi1 = 0.841344746068542948585;
    const double pGauss = guess + a * phi1;
    CHECK(psychometricThreshold(PsychometricShape::Gauss, pGauss, mu, sigma, guess, lapse) ==
          Approx(mu + sigma).epsilon(1e-13));
    CHECK(psychometricSlope(PsychometricShape::Gauss, mu + sigma, mu, sigma, guess, lapse) ==
          Approx(a * std::exp(-0.5) / (std::sqrt(2.0 * std::numbers::pi) * sigma)).epsilon(1e-14));
    // Logistic: q = 5/6 gives mu + sigma log 5 and slope a q (1 - q) / sigma.
    const double q = 5.0 / 6.0;
    const double pLogistic = guess + a * q;
    CHECK(psychometricThreshold(PsychometricShape::Logistic, pLogistic, mu, sigma, guess, lapse) ==
          Approx(mu + sigma * std::log(5.0)).epsilon(1e-13));
    CHECK(psychometricSlope(PsychometricShape::Logistic, mu + sigma * std::log(5.0), mu, sigma,
                            guess, lapse) == Approx(a * q * (1.0 - q) / sigma).epsilon(1e-13));
    // Weibull (alpha = 2, beta = 3): F(alpha) = 1 - 1/e, slope a beta / (alpha e).
    const double pWeibull = guess + a * (1.0 - std::exp(-1.0));
    CHECK(psychometricThreshold(PsychometricShape::Weibull, pWeibull, 2.0, 3.0, guess, lapse) ==
          Approx(2.0).epsilon(1e-13));
    CHECK(psychometricSlope(PsychometricShape::Weibull, 2.0, 2.0, 3.0, guess, lapse) ==
          Approx(a * 3.0 / (2.0 * std::exp(1.0))).epsilon(1e-13));
    CHECK(psychometricValue(PsychometricShape::Weibull, 2.0, 2.0, 3.0, guess, lapse) ==
          Approx(pWeibull).epsilon(1e-15));
  }
  SECTION("a fit through two levels has the threshold and slope of the saturated model") {
    // Two levels, two parameters: the MLE makes psi equal the observed proportions, 0.6 and
    // 0.9, so F(1) = 0.2 and F(3) = 0.8: mu = 2 and sigma = 1 / Phi^-1(0.8), with
    // Phi^-1(0.8) = 0.841621233572914 (published tables / R qnorm).
    const std::vector<LevelCount> data = {{1.0, 6, 10}, {3.0, 9, 10}};
    PsychometricOptions options;
    options.thresholdProportion = 0.8;
    const PsychometricFit fit = fitPsychometric(data, options);
    const double z80 = 0.841621233572914;
    const double wantSigma = 1.0 / z80;
    // q = (0.8 - 0.5) / 0.5 = 0.6; Phi^-1(0.6) = 0.253347103135800.
    const double z60 = 0.253347103135800;
    CHECK(fit.mu == Approx(2.0).epsilon(1e-9));
    CHECK(fit.sigma == Approx(wantSigma).epsilon(1e-9));
    REQUIRE(fit.threshold);
    REQUIRE(fit.slopeAtThreshold);
    CHECK(*fit.threshold == Approx(2.0 + wantSigma * z60).epsilon(1e-9));
    CHECK(*fit.slopeAtThreshold ==
          Approx(0.5 * std::exp(-0.5 * z60 * z60) / (std::sqrt(2.0 * std::numbers::pi) * wantSigma))
              .epsilon(1e-9));
  }
}

TEST_CASE("Counts exactly at integer expectations give the true logistic to 1e-9") {
  // Logistic with mu = 0, sigma = 1 at x = +-ln 9, +-ln 3, 0 has F = 0.1, 0.25, 0.5, 0.75, 0.9
  // and, with guess 0.5, psi = 0.55, 0.625, 0.75, 0.875, 0.95: with 40 trials per level the
  // expected counts 22, 25, 30, 35, 38 are whole numbers, so the MLE is exactly the truth.
  const double ln3 = std::log(3.0);
  const double ln9 = std::log(9.0);
  const std::vector<LevelCount> data = {
      {-ln9, 22, 40}, {-ln3, 25, 40}, {0.0, 30, 40}, {ln3, 35, 40}, {ln9, 38, 40}};
  PsychometricOptions options;
  options.shape = PsychometricShape::Logistic;
  const PsychometricFit fit = fitPsychometric(data, options);
  CHECK(fit.converged);
  CHECK(std::abs(fit.mu) < 1e-9);
  CHECK(std::abs(fit.sigma - 1.0) < 1e-9);
  // The threshold at 0.75 is where F = 1/2, x = mu; the slope there is 0.5 * 1/4 / sigma.
  REQUIRE(fit.threshold);
  CHECK(std::abs(*fit.threshold) < 1e-9);
  CHECK(std::abs(*fit.slopeAtThreshold - 0.125) < 1e-9);
  // Every count equals its expectation: the deviance is 0.
  CHECK(fit.deviance < 1e-12);
}

TEST_CASE("A free guess whose fit lies above the threshold proportion leaves the threshold empty") {
  // Flat at 90 % correct: the fitted lower asymptote is at least 0.8 (psi = 0.9 everywhere),
  // so psi never equals 0.75 and there is no threshold, only a note.
  const std::vector<LevelCount> data = {
      {1.0, 90, 100}, {2.0, 90, 100}, {3.0, 90, 100}, {4.0, 90, 100}};
  PsychometricOptions options;
  options.guessFree = true;
  const PsychometricFit fit = fitPsychometric(data, options);
  CHECK(fit.guess > 0.75);
  CHECK_FALSE(fit.threshold.has_value());
  CHECK_FALSE(fit.slopeAtThreshold.has_value());
  CHECK_THAT(fit.note, Catch::Contains("no threshold: the fitted psi spans ("));
  CHECK_THAT(fit.note, Catch::Contains("which excludes 0.75"));
}

TEST_CASE("A free lapse with an error-free top level stays exactly on its bound of 0") {
  const std::vector<LevelCount> data = {
      {1.0, 52, 100}, {2.0, 60, 100}, {3.0, 78, 100}, {4.0, 93, 100}, {5.0, 100, 100}};
  PsychometricOptions options;
  options.lapseFree = true;
  const PsychometricFit fit = fitPsychometric(data, options);
  CHECK(fit.converged);
  CHECK(fit.lapse == 0.0);
  // KKT: raising the lapse from 0 lowers the likelihood (the test's own one).
  const double h = 1e-7;
  CHECK(testLogLik(data, PsychometricShape::Gauss, fit.mu, fit.sigma, 0.5, h) <
        testLogLik(data, PsychometricShape::Gauss, fit.mu, fit.sigma, 0.5, 0.0));
}

TEST_CASE("Perfectly separable data drive sigma to its lower bound without NaN") {
  // Chance below 3.5, all correct above: a step fits as well as the saturated model.
  const std::vector<LevelCount> data = {{1.0, 5, 10},  {2.0, 5, 10},  {3.0, 5, 10},
                                        {4.0, 10, 10}, {5.0, 10, 10}, {6.0, 10, 10}};
  const PsychometricFit fit = fitPsychometric(data, {});
  CHECK_FALSE(fit.converged);
  CHECK(fit.note == "sigma reached its lower bound (1e-6 x level range): the data are perfectly "
                    "separable (a step fits them as well as any slope), so mu is not identified "
                    "and sigma is only a bound");
  CHECK(fit.sigma == Approx(5e-6).epsilon(1e-5));
  CHECK(fit.mu > 3.0);
  CHECK(fit.mu < 4.0);
  REQUIRE(fit.threshold);
  REQUIRE(fit.slopeAtThreshold);
  CHECK(std::isfinite(*fit.threshold));
  CHECK(std::isfinite(*fit.slopeAtThreshold));
  CHECK(std::isfinite(fit.logLikelihood));
  CHECK(fit.deviance < 1e-6);
}

TEST_CASE("A fit that did not converge gets no bootstrap intervals, and the note says why") {
  // The case: levels 1, 1, 2, 3, 4, 4 with answers 0, 0, 0, 1, 1, 1 are separable; every
  // resample from the step lands on the same bound, a zero-width interval that is no interval.
  const std::vector<LevelCount> data = {{1.0, 0, 2}, {2.0, 0, 1}, {3.0, 1, 1}, {4.0, 2, 2}};
  PsychometricOptions options;
  options.bootstrapSamples = 50;
  const PsychometricFit fit = fitPsychometric(data, options);
  CHECK_FALSE(fit.converged);
  CHECK_FALSE(fit.muCi);
  CHECK_FALSE(fit.sigmaCi);
  CHECK_FALSE(fit.thresholdCi);
  CHECK_THAT(fit.note, Catch::EndsWith("; no bootstrap intervals: the fit did not converge, so "
                                       "resampling from it only repeats the bound"));
}

TEST_CASE("Data that never rise above chance are reported as not located") {
  const std::vector<LevelCount> data = {{1.0, 40, 100}, {2.0, 45, 100}, {3.0, 42, 100}};
  const PsychometricFit fit = fitPsychometric(data, {});
  CHECK_FALSE(fit.converged);
  CHECK_FALSE(fit.note.empty());
  CHECK(std::isfinite(fit.mu));
  CHECK(std::isfinite(fit.sigma));
  CHECK(std::isfinite(fit.logLikelihood));
}

TEST_CASE("Bootstrap intervals are bit-reproducible from their seed") {
  PsychometricOptions options;
  options.bootstrapSamples = 200;
  options.bootstrapSeed = 42;
  const PsychometricFit a = fitPsychometric(smallData, options);
  const PsychometricFit b = fitPsychometric(smallData, options);
  REQUIRE(a.muCi);
  REQUIRE(a.sigmaCi);
  REQUIRE(a.thresholdCi);
  CHECK(std::memcmp(&*a.muCi, &*b.muCi, sizeof(Interval)) == 0);
  CHECK(std::memcmp(&*a.sigmaCi, &*b.sigmaCi, sizeof(Interval)) == 0);
  CHECK(std::memcmp(&*a.thresholdCi, &*b.thresholdCi, sizeof(Interval)) == 0);
  options.bootstrapSeed = 43;
  const PsychometricFit c = fitPsychometric(smallData, options);
  CHECK(c.muCi->low != a.muCi->low);
  // The intervals bracket the estimate.
  CHECK(a.muCi->low < a.mu);
  CHECK(a.mu < a.muCi->high);
  CHECK(a.sigmaCi->low < a.sigma);
  CHECK(a.sigma < a.sigmaCi->high);
  REQUIRE(a.threshold);
  CHECK(a.thresholdCi->low < *a.threshold);
  CHECK(*a.threshold < a.thresholdCi->high);
  PsychometricOptions none;
  CHECK_FALSE(fitPsychometric(smallData, none).muCi);
}

TEST_CASE("Bootstrap intervals cover the truth about as often as their level says") {
  // 60 simulated experiments from a known Gauss; each gets a 95 % bootstrap interval of mu.
  const double mu = 2.0, sigma = 1.0;
  const std::vector<double> levels = {0.0, 1.0, 2.0, 3.0, 4.0};
  depthcue::Random random(7);
  int covered = 0;
  double widthSum = 0.0;
  const int experiments = 60;
  for (int e = 0; e < experiments; ++e) {
    std::vector<LevelCount> data;
    for (double x : levels) {
      std::size_t k = 0;
      for (int t = 0; t < 40; ++t) {
        k += random.chance(testPsi(PsychometricShape::Gauss, x, mu, sigma, 0.5, 0.0)) ? 1 : 0;
      }
      data.push_back({x, k, 40});
    }
    PsychometricOptions options;
    options.bootstrapSamples = 100;
    options.bootstrapSeed = static_cast<std::uint64_t>(e) + 1;
    const PsychometricFit fit = fitPsychometric(data, options);
    covered += fit.muCi->low <= mu && mu <= fit.muCi->high ? 1 : 0;
    widthSum += fit.muCi->high - fit.muCi->low;
  }
  // Binomial(60, 0.95) lies in [52, 60] with probability > 0.99.
  CHECK(covered >= 52);
  // Fisher information of this design puts the standard error of mu near 0.23, so a 95 %
  // interval is about 0.9 wide; a wrong resampling scale would miss this band.
  CHECK(widthSum / experiments > 0.6);
  CHECK(widthSum / experiments < 1.4);
}

TEST_CASE("Every degenerate input gets a clear error") {
  PsychometricOptions options;
  requireDomainError([&] { fitPsychometric({}, options); }, "psychometric fit: no data");
  const std::vector<LevelCount> zeroTotal = {{1.0, 3, 5}, {2.0, 0, 0}};
  requireDomainError([&] { fitPsychometric(zeroTotal, options); },
                     "psychometric fit: level 2 (row 2): total is 0");
  const std::vector<LevelCount> tooMany = {{1.0, 6, 5}, {2.0, 1, 2}};
  requireDomainError([&] { fitPsychometric(tooMany, options); },
                     "psychometric fit: level 1 (row 1): 6 correct of 5 trials");
  const std::vector<LevelCount> notFinite = {{1.0, 3, 5}, {NAN, 1, 2}};
  requireDomainError([&] { fitPsychometric(notFinite, options); },
                     "psychometric fit: row 2: level is not finite");
  const std::vector<LevelCount> oneLevel = {{2.5, 3, 5}, {2.5, 4, 5}};
  requireDomainError([&] { fitPsychometric(oneLevel, options); },
                     "psychometric fit: all trials are at one level (2.5), so sigma is not "
                     "identifiable; need at least two distinct levels");
  PsychometricOptions weibull;
  weibull.shape = PsychometricShape::Weibull;
  const std::vector<LevelCount> negative = {{1.0, 3, 5}, {-0.5, 1, 2}};
  requireDomainError(
      [&] { fitPsychometric(negative, weibull); },
      "psychometric fit: level -0.5 (row 2) is negative; the Weibull needs levels >= 0");
  const std::vector<LevelCount> zeroAndOne = {{0.0, 3, 5}, {1.0, 4, 5}};
  requireDomainError([&] { fitPsychometric(zeroAndOne, weibull); },
                     "psychometric fit: fewer than two distinct positive levels, so the "
                     "Weibull's alpha and beta are not identifiable");

  // Each bad option alone, with its message.
  const std::vector<std::pair<std::function<void(PsychometricOptions&)>, std::string>> badOptions =
      {
          {[](PsychometricOptions& o) { o.guess = 1.0; },
           "psychometric fit: guess rate must lie in [0, 1), got 1"},
          {[](PsychometricOptions& o) { o.guess = -0.1; },
           "psychometric fit: guess rate must lie in [0, 1), got -0.1"},
          {[](PsychometricOptions& o) { o.lapse = 1.5; },
           "psychometric fit: lapse rate must lie in [0, 1), got 1.5"},
          {[](PsychometricOptions& o) {
             o.lapseFree = true;
             o.lapseMax = 0.0;
           },
           "psychometric fit: lapseMax must lie in (0, 1) for a free lapse, got 0"},
          {[](PsychometricOptions& o) {
             o.guess = 0.6;
             o.lapse = 0.4;
           },
           "psychometric fit: guess 0.6 + lapse 0.4 must be below 1"},
          {[](PsychometricOptions& o) {
             o.guessFree = true;
             o.lapse = 0.9999999;
           },
           "psychometric fit: lapse 0.9999999 leaves no room for a free guess rate"},
          {[](PsychometricOptions& o) { o.thresholdProportion = 1.2; },
           "psychometric fit: threshold proportion must lie in (0, 1), got 1.2"},
          {[](PsychometricOptions& o) { o.thresholdProportion = 0.45; },
           "threshold proportion 0.45 is unreachable: psi spans (0.5, 1) with guess "
           "0.5 and lapse 0"},
          {[](PsychometricOptions& o) {
             o.lapse = 0.05;
             o.thresholdProportion = 0.96;
           },
           "threshold proportion 0.96 is unreachable: psi spans (0.5, 0.95) with "
           "guess 0.5 and lapse 0.05"},
          {[](PsychometricOptions& o) { o.ciLevel = 1.0; },
           "psychometric fit: ciLevel must lie in (0, 1), got 1"},
          {[](PsychometricOptions& o) { o.bootstrapSamples = 1; },
           "psychometric fit: bootstrapSamples must be 0 or at least 2, got 1"},
          {[](PsychometricOptions& o) {
             o.start = PsychometricStart{1.0, -2.0};
           },
           "psychometric fit: start sigma must be positive and finite and mu finite, "
           "got mu 1 and sigma -2"},
      };
  for (const auto& [set, message] : badOptions) {
    PsychometricOptions bad;
    set(bad);
    requireDomainError([&] { fitPsychometric(smallData, bad); }, message);
  }
  weibull.start = PsychometricStart{0.0, 2.0};
  requireDomainError([&] { fitPsychometric(smallData, weibull); },
                     "psychometric fit: start alpha must be positive and finite, got 0");

  // Free guess: reachable is only known after the fit; the fitted guess is above 0.3 here.
  // That is not an error (other groups of an analysis must still be reported): the fit has
  // no threshold and says why in its note.
  PsychometricOptions freeGuess;
  freeGuess.guessFree = true;
  freeGuess.thresholdProportion = 0.3;
  const std::vector<LevelCount> high = {{1.0, 60, 100}, {2.0, 70, 100}, {3.0, 95, 100}};
  const PsychometricFit unreachable = fitPsychometric(high, freeGuess);
  CHECK(unreachable.guess > 0.3);
  CHECK_FALSE(unreachable.threshold.has_value());
  CHECK_THAT(unreachable.note, Catch::Contains("which excludes 0.3"));

  const std::vector<double> levels = {1.0, 2.0};
  const std::vector<int> one = {1};
  requireDomainError([&] { countTrials(levels, one); },
                     "countTrials: 2 levels but 1 correct values");
  const std::vector<int> two = {1, 2};
  requireDomainError([&] { countTrials(levels, two); },
                     "countTrials: trial 2: correct must be 0 or 1, got 2");
  const std::vector<double> infLevel = {1.0, INFINITY};
  const std::vector<int> ok = {1, 0};
  requireDomainError([&] { countTrials(infLevel, ok); },
                     "countTrials: trial 2: level is not finite");

  requireDomainError(
      [] { psychometricThreshold(PsychometricShape::Gauss, 0.75, 1.0, 0.0, 0.5, 0.0); },
      "psychometric sigma must be positive and finite and mu finite, got mu 1 and "
      "sigma 0");
  requireDomainError(
      [] { psychometricValue(PsychometricShape::Weibull, 1.0, -1.0, 2.0, 0.5, 0.0); },
      "Weibull parameters must be positive and finite, got alpha -1 and beta 2");
}

TEST_CASE("The deviance's goodness of fit: chi-squared and parametric-bootstrap p") {
  using namespace depthcue::analysis;
  // Counts drawn from a Gauss (mu 3, sigma 1, guess 0.5) at 7 levels, 40 trials each: the
  // model is true, so the fit is good.
  depthcue::Random random(11);
  std::vector<LevelCount> good;
  for (int i = 0; i < 7; ++i) {
    const double x = 1.0 + i * 0.7;
    const double psi = psychometricValue(PsychometricShape::Gauss, x, 3.0, 1.0, 0.5, 0.0);
    std::size_t k = 0;
    for (int t = 0; t < 40; ++t) {
      k += random.chance(psi) ? 1 : 0;
    }
    good.push_back({x, k, 40});
  }
  PsychometricOptions options;
  options.bootstrapSamples = 200;
  options.bootstrapSeed = 5;
  const PsychometricFit fit = fitPsychometric(good, options);
  CHECK(fit.devianceDf == 5.0); // 7 levels - mu - sigma
  REQUIRE(fit.devianceChiSquareP);
  REQUIRE(fit.devianceBootstrapP);
  // The chi-squared p is the upper tail at the deviance, for df = 5 in closed form:
  // P(chi2(5) > D) = erfc(sqrt(D/2)) + exp(-D/2) sqrt(2D/pi) (1 + D/3), independent of
  // Boost's incomplete gamma.
  const double d = fit.deviance;
  CHECK(*fit.devianceChiSquareP ==
        Approx(std::erfc(std::sqrt(d / 2.0)) +
               std::exp(-d / 2.0) * std::sqrt(2.0 * d / std::numbers::pi) * (1.0 + d / 3.0))
            .epsilon(1e-12));
  CHECK(*fit.devianceChiSquareP > 0.05);
  CHECK(*fit.devianceBootstrapP > 0.05);
  CHECK(*fit.devianceBootstrapP <= 1.0);
  // The same seed gives the same p.
  CHECK(*fitPsychometric(good, options).devianceBootstrapP == *fit.devianceBootstrapP);

  // A level far off the curve (its middle level at chance) is a bad fit by both measures;
  // the bootstrap p cannot go below 1 / (N + 1).
  std::vector<LevelCount> bad = good;
  bad[3].correct = 16; // 40 % where the curve says 75 %
  bad[4].correct = 40;
  const PsychometricFit poor = fitPsychometric(bad, options);
  CHECK(*poor.devianceChiSquareP < 0.01);
  CHECK(*poor.devianceBootstrapP < 0.05);
  CHECK(*poor.devianceBootstrapP >= 1.0 / 201.0);

  // A free lapse is one more parameter; no bootstrap, no bootstrap p.
  PsychometricOptions lapse;
  lapse.lapseFree = true;
  const PsychometricFit free = fitPsychometric(good, lapse);
  CHECK(free.devianceDf == 4.0);
  CHECK(!free.devianceBootstrapP);
  // Two levels and two parameters leave no degree of freedom.
  const std::vector<LevelCount> two = {{1.0, 22, 40}, {3.0, 35, 40}};
  CHECK(!fitPsychometric(two, PsychometricOptions{}).devianceChiSquareP);
}
