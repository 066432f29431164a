#pragma once

// A binomial generalized linear mixed model for trial-level answers: correct (0/1) on fixed
// effects x with random effects b_s per subject s,
//
//   P(correct) = F(xᵀβ + zᵀb_s),   b_s ~ N(0, Σ),   F the logistic or normal CDF,
//
// z = (1) for a random intercept, or z = x (every fixed column, intercept included) for
// random slopes, as lme4's (1 | subject) and (1 + x | subject). Fitted by maximum likelihood
// of the marginal likelihood, each subject's integral over b_s by adaptive Gauss–Hermite
// quadrature (Pinheiro & Bates 1995) centred at the integrand's mode with its curvature;
// one point is the Laplace approximation. More points need a scalar random effect, as in
// lme4's glmer(nAGQ > 1).
//
// The log-likelihood is the Bernoulli one (no binomial coefficients: cells aggregate trials
// whose x and subject agree, which changes nothing), as glmer reports for 0/1 responses.
// Σ = Λ Λᵀ with Λ lower triangular; its parameters θ (Λ by columns, as lme4's θ) and β are
// found by Nelder–Mead from β of the ordinary GLM and θ = 1 (lme4's start), then polished by
// Newton with central-difference derivatives. Standard errors: the β block of the inverse
// Hessian of −log L over (θ, β) (lme4's use.hessian = TRUE), or over β alone where a
// variance is at 0 (a singular fit), which the result then says.

#include "depthcue/analysis/numerics.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace depthcue::analysis {

enum class GlmmLink { Logit, Probit };

// One cell: the trials of one subject at one row of the fixed-effects design.
// With random slopes, z is the random-effects row (empty: z = x); a likelihood-ratio test
// of a fixed term keeps the full model's z while it drops columns of x.
struct GlmmCell {
  std::size_t subject = 0;
  std::vector<double> x; // the fixed-effects row, the intercept's 1 first
  double successes = 0.0, trials = 0.0;
  std::vector<double> z;
};

struct GlmmOptions {
  GlmmLink link = GlmmLink::Logit;
  bool randomSlopes = false;            // z = x instead of z = (1)
  int quadraturePoints = 1;             // 1: Laplace; up to 25 for a random intercept
  std::vector<std::string> columnNames; // the fixed columns' names, for messages (optional)
};

struct GlmmFit {
  std::vector<double> beta, se, z, p; // per fixed column: estimate, SE, Wald z, two-sided p
  Matrix covariance;                  // Σ of the random effects (d × d)
  std::vector<double> theta;          // Λ by columns
  double logLikelihood = 0.0;
  double deviance = 0.0; // −2 log L
  double aic = 0.0, bic = 0.0;
  std::size_t parameters = 0, subjects = 0;
  double trials = 0.0;
  bool converged = false;
  bool singular = false; // a random-effect variance at 0 (or Σ singular): SEs over β alone
  // False where the Hessian at the optimum is not positive definite: the SEs are then NaN and
  // converged is false.
  bool hessianPositiveDefinite = true;
  // A coefficient beyond ±10 on the link scale: a condition at floor or ceiling drives it
  // towards infinity (quasi-separation), where its SE and Wald test mean little.
  bool separation = false;
  int evaluations = 0;
};

// Throws DomainError for no cells, rows of different length or without the intercept's
// leading 1, successes outside [0, trials], a subject index past the count, fewer than two
// subjects, quadrature points outside 1..25 or above 1 with random slopes, or a fixed-effects
// design that is rank-deficient (a column that is a combination of the ones before it,
// named from options.columnNames where given).
GlmmFit fitGlmm(const std::vector<GlmmCell>& cells, std::size_t subjects,
                const GlmmOptions& options);

// log L at given θ (Λ by columns) and β: the likelihood itself, for checks against another
// implementation's parameters and for profiles. Throws as fitGlmm, and DomainError for
// parameter vectors of the wrong length.
double glmmLogLikelihood(const std::vector<GlmmCell>& cells, std::size_t subjects,
                         const GlmmOptions& options, const std::vector<double>& theta,
                         const std::vector<double>& beta);

// The nodes and weights of n-point Gauss–Hermite quadrature for ∫ f(x) exp(−x²) dx, by the
// eigen-decomposition of the Jacobi matrix (Golub & Welsch 1969); nodes ascending.
struct GaussHermiteRule {
  std::vector<double> nodes, weights;
};
GaussHermiteRule gaussHermite(int n);

} // namespace depthcue::analysis
