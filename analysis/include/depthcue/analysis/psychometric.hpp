#pragma once

// Maximum-likelihood psychometric functions
//   psi(x) = guess + (1 - guess - lapse) * F(x; mu, sigma)
// with F one of
//   Gauss     F = Phi((x - mu) / sigma)
//   Logistic  F = 1 / (1 + exp(-(x - mu) / sigma))
//   Weibull   F = 1 - exp(-(x / alpha)^beta), x >= 0; reported as mu = alpha (the scale, in
//             the units of x) and sigma = beta (the dimensionless shape). Internally it is
//             fitted as a Gumbel on log x with location log(alpha) and scale 1 / beta.
//
// The log-likelihood is sum_i k_i log psi(x_i) + (n_i - k_i) log(1 - psi(x_i)), without
// the binomial coefficients, so trial-level rows and their counts give the same value.
// psi and 1 - psi are each computed directly (1 - psi from the complementary F, so neither
// loses digits to cancellation) and floored at 1e-300 only where they underflow (|z| > ~37
// for the Gauss); that keeps log(0) out of the sum far from any optimum.
//
// Optimiser: a grid search over (mu, log sigma) (and three values each of a free guess and
// lapse), Nelder-Mead on transformed parameters (log sigma, logit-bounded guess and lapse)
// with restarts from the three best distinct grid points, each polished by a projected
// Newton method on (mu, log sigma, guess, lapse) with the analytic Hessian and Bertsekas'
// epsilon-active set, so bound constraints hold exactly (an optimum at lapse = 0 is 0). A fit
// is `converged` when the last Newton step was below 1e-10 relative and the Hessian, scaled to
// the level range, has every eigenvalue above 1e-6 per trial. With a free guess and lapse the
// likelihood can have several local maxima; the best one found is returned.
//
// Bounds: sigma (for the Weibull 1 / beta on log x) lies in [1e-6, 1e3] * spread, where
// spread is the range of the (log-)levels, and mu (Weibull: log alpha) within 100 spreads of
// the levels. Perfectly separable data drive sigma to its lower bound; a fit at a bound of
// sigma or mu reports converged = false and says so in `note` (at the lower sigma bound mu is
// not identified beyond lying between the levels that separate the data).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace depthcue::analysis {

enum class PsychometricShape { Gauss, Logistic, Weibull };

// Trials at one stimulus level: `correct` of `total` answers were correct.
struct LevelCount {
  double level = 0.0;
  std::size_t correct = 0;
  std::size_t total = 0;
};

// Counts trial-level rows (level, 0/1 correct) per distinct level, sorted by level. Throws
// DomainError when the spans differ in length, a level is not finite or a correct value is
// not 0 or 1 ("trial 4: correct must be 0 or 1, got 2").
std::vector<LevelCount> countTrials(std::span<const double> levels, std::span<const int> correct01);

// A starting point for the optimiser in place of the grid search (Weibull: mu = alpha,
// sigma = beta). Within the basin of the optimum the result does not depend on it (tests
// show this to 1e-8); a start in another basin can end at another local maximum.
struct PsychometricStart {
  double mu = 0.0;
  double sigma = 1.0;
};

struct PsychometricOptions {
  PsychometricShape shape = PsychometricShape::Gauss;
  double guess = 0.5;     // fixed guess rate, or the start value when guessFree
  bool guessFree = false; // free guess lies in [0, 1 - lapse bound - 1e-6]
  double lapse = 0.0;     // fixed lapse rate, or the start value when lapseFree
  bool lapseFree = false; // free lapse lies in [0, lapseMax]
  double lapseMax = 0.1;
  double thresholdProportion = 0.75; // proportion correct of the threshold
  std::size_t bootstrapSamples = 0;  // 0: no bootstrap; otherwise at least 2
  // Seeds the portable RNG of the bootstrap: the same seed redraws the same samples. The
  // draws are chance(psi) with psi computed through erfc/exp (libm), so the intervals are
  // reproducible bit for bit on one libm; another libm may differ in psi's last bit, which
  // can flip a draw that lands exactly on it and so move an interval slightly.
  std::uint64_t bootstrapSeed = 1;
  double ciLevel = 0.95;
  std::optional<PsychometricStart> start; // empty: grid search
};

struct Interval {
  double low = 0.0;
  double high = 0.0;
};

struct PsychometricFit {
  double mu = 0.0, sigma = 0.0; // Weibull: mu = scale alpha, sigma = shape beta
  double guess = 0.0, lapse = 0.0;
  // x where psi(x) = thresholdProportion, and d psi / dx there. Empty when a free guess or
  // lapse puts the fitted asymptotes (guess, 1 - lapse) around a range that excludes the
  // proportion; `note` then says so (with fixed asymptotes such a request is an error).
  std::optional<double> threshold;
  std::optional<double> slopeAtThreshold;
  double logLikelihood = 0.0; // without binomial coefficients (see above)
  double deviance = 0.0;      // 2 (logLikelihood of the saturated model - logLikelihood)
  // Goodness of fit. devianceDf: levels minus free parameters (the chi-squared reference,
  // which holds only with many trials per level); devianceChiSquareP its upper tail, empty
  // for df < 1. devianceBootstrapP: (1 + samples whose deviance >= the observed) /
  // (1 + samples), the parametric-bootstrap p of Wichmann & Hill (2001), with the bootstrap.
  double devianceDf = 0.0;
  std::optional<double> devianceChiSquareP, devianceBootstrapP;
  std::size_t trials = 0;
  bool converged = false; // false when sigma sits at a bound (see `note`)
  int iterations = 0;     // Nelder-Mead plus Newton iterations
  std::string note;       // empty when converged and the threshold exists, otherwise why not
  // Parametric-bootstrap percentile intervals (type 7 quantiles), set when
  // bootstrapSamples > 0 and the fit converged (otherwise `note` says why there are none).
  // Each sample redraws every level's count from the fitted psi by
  // summing Bernoulli trials with depthcue::Random(bootstrapSeed).chance(psi) and refits.
  std::optional<Interval> muCi, sigmaCi, thresholdCi;
  // Bootstrap samples whose fitted guess/lapse made the threshold unreachable; they are left
  // out of thresholdCi (possible only with a free guess or lapse).
  std::size_t bootstrapDropped = 0;
};

// Throws DomainError for: no data, a level with total 0 or correct > total, a non-finite
// level, a negative level for the Weibull, fewer than two distinct (Weibull: positive) levels,
// guess/lapse/lapseMax/thresholdProportion/ciLevel out of range, a threshold proportion
// outside (guess, 1 - lapse), or bootstrapSamples == 1.
PsychometricFit fitPsychometric(std::span<const LevelCount> data,
                                const PsychometricOptions& options);

// Likelihood-ratio tests of psychometric functions across conditions (groups of counts),
// with the guess and lapse rates fixed (as given in the options) for every group:
//   separate:        each group its own mu and sigma (the sum of the groups' fits);
//   equal threshold: one threshold T (at options.thresholdProportion) shared, each group its
//                    own sigma (mu_g follows from T and sigma_g);
//   equal slope:     one sigma shared (the spread; the Weibull's shape beta), each group its
//                    own mu;
//   identical:       one function for all (the fit of the pooled counts).
// Each constrained model against the separate one: chi-squared on k − 1, k − 1 and 2 (k − 1)
// df. The constrained maxima are found by nested Brent searches (the shared parameter
// outside, each group's own parameter inside), from the separate fits.
struct LikelihoodRatioTest {
  double chiSquare = 0.0, df = 0.0, p = 1.0;
};

struct PsychometricComparison {
  double logLikSeparate = 0.0, logLikEqualThreshold = 0.0, logLikEqualSlope = 0.0,
         logLikIdentical = 0.0;
  double commonThreshold = 0.0; // the equal-threshold model's T
  double commonSigma = 0.0;     // the equal-slope model's sigma (Weibull: beta)
  LikelihoodRatioTest equalThreshold, equalSlope, identical;
};

// Throws DomainError for fewer than two groups, a free guess or lapse, or a group whose own
// fit fails or does not converge ("group 2: ...", 1-based), and fitPsychometric's errors.
PsychometricComparison comparePsychometric(std::span<const std::vector<LevelCount>> groups,
                                           const PsychometricOptions& options);

// psi(x) for the given parameters (Weibull: mu = alpha, sigma = beta).
double psychometricValue(PsychometricShape shape, double x, double mu, double sigma, double guess,
                         double lapse);

// Log-likelihood of counts under psi with the given parameters (as in fitPsychometric).
double psychometricLogLikelihood(std::span<const LevelCount> data, PsychometricShape shape,
                                 double mu, double sigma, double guess, double lapse);

// x where psi(x) = p; throws DomainError when p is not inside (guess, 1 - lapse).
double psychometricThreshold(PsychometricShape shape, double p, double mu, double sigma,
                             double guess, double lapse);

// d psi / dx at x.
double psychometricSlope(PsychometricShape shape, double x, double mu, double sigma, double guess,
                         double lapse);

} // namespace depthcue::analysis
