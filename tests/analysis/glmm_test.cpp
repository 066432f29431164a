// The binomial GLMM against lme4 1.1-31's glmer on the same cells: data/glmm.R wrote
// data/glmm_r.txt (simulated trials aggregated per subject and condition, and each fit).
#include "depthcue/analysis/glmm.hpp"
#include "depthcue/core/error.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

using namespace depthcue;
using namespace depthcue::analysis;

namespace {

const std::filesystem::path kFixture =
    std::filesystem::path(DEPTHCUE_SOURCE_DIR) / "tests/analysis/data/glmm_r.txt";

struct LmeFit {
  double logLik = 0.0, tightLogLik = 0.0;
  std::vector<double> beta, se, theta, seExact;
};

struct Fixture {
  std::map<std::string, std::vector<GlmmCell>> cells;
  std::map<std::string, LmeFit> fits;
};

Fixture fixture() {
  Fixture out;
  std::ifstream in(kFixture);
  REQUIRE(in);
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string kind, label;
    fields >> kind >> label;
    if (kind == "cell") {
      std::vector<double> numbers;
      for (double v = 0.0; fields >> v;) {
        numbers.push_back(v);
      }
      GlmmCell cell;
      cell.subject = static_cast<std::size_t>(numbers.front());
      cell.x.assign(numbers.begin() + 1, numbers.end() - 2);
      cell.successes = numbers[numbers.size() - 2];
      cell.trials = numbers.back();
      out.cells[label].push_back(cell);
    } else if (kind == "fit") {
      LmeFit& fit = out.fits[label];
      std::vector<double>* list = nullptr;
      for (std::string word; fields >> word;) {
        if (word == "loglik") {
          fields >> fit.logLik;
        } else if (word == "beta") {
          list = &fit.beta;
        } else if (word == "se") {
          list = &fit.se;
        } else if (word == "theta") {
          list = &fit.theta;
        } else if (word == "se_exact") {
          list = &fit.seExact;
        } else if (word == "tight_loglik") {
          list = nullptr;
          fields >> fit.tightLogLik;
        } else if (word == "singular") {
          list = nullptr;
          fields >> word;
        } else if (list) {
          list->push_back(std::stod(word));
        }
      }
    }
  }
  return out;
}

std::size_t subjectsOf(const std::vector<GlmmCell>& cells) {
  std::size_t n = 0;
  for (const GlmmCell& c : cells) {
    n = std::max(n, c.subject + 1);
  }
  return n;
}

// The likelihood first: ours at lme4's estimates equals lme4's own deviance function there
// (its penalized IRLS run tight). Then the optimum: lme4's estimates within 1e-4 relative
// on the fixed effects (the bound), or ours the better optimum by that same exact
// likelihood. SEs against numDeriv's Hessian of lme4's tight deviance, and within 0.3 % of
// glmer's reported ones (its finite-difference Hessian of the default, looser deviance).
void compare(const std::vector<GlmmCell>& cells, const GlmmOptions& options, const LmeFit& lme) {
  const std::size_t n = subjectsOf(cells);
  const GlmmFit ours = fitGlmm(cells, n, options);
  const double atLme = glmmLogLikelihood(cells, n, options, lme.theta, lme.beta);
  INFO(std::setprecision(15) << "ours " << ours.logLikelihood << ", ours at lme4's estimates "
                             << atLme << ", lme4 tight " << lme.tightLogLik << ", lme4 reported "
                             << lme.logLik);
  // For probit lme4's penalized IRLS (Fisher scoring on a non-canonical link) converges
  // only linearly and cannot go past tolPwrss = 1e-13 (at 1e-15 it stops with
  // "PIRLS step-halvings failed"): there it stays 9e-8 in log L (6e-11 relative) from ours.
  CHECK(atLme == Approx(lme.tightLogLik).epsilon(options.link == GlmmLink::Logit ? 1e-12 : 1e-10));
  CHECK(ours.logLikelihood >= lme.tightLogLik - 1e-9);
  const bool betterOptimum = ours.logLikelihood > lme.tightLogLik + 1e-7;
  REQUIRE(ours.beta.size() == lme.beta.size());
  for (std::size_t j = 0; j < lme.beta.size(); ++j) {
    INFO("beta " << j << " ours " << ours.beta[j] << " lme4 " << lme.beta[j]);
    CHECK((ours.beta[j] == Approx(lme.beta[j]).epsilon(1e-4) || betterOptimum));
    CHECK(ours.se[j] == Approx(lme.seExact[j]).epsilon(betterOptimum ? 2e-3 : 1e-4));
    // At a different optimum (the random-slope fixture: ours higher by 1.4e-4 in log L) the
    // SEs differ by up to 0.5 %.
    CHECK(ours.se[j] == Approx(lme.se[j]).epsilon(betterOptimum ? 1e-2 : 3e-3));
  }
  REQUIRE(ours.theta.size() == lme.theta.size());
  for (std::size_t t = 0; t < lme.theta.size(); ++t) {
    INFO("theta " << t << " ours " << ours.theta[t] << " lme4 " << lme.theta[t]);
    CHECK((ours.theta[t] == Approx(lme.theta[t]).epsilon(1e-3).margin(1e-4) || betterOptimum));
  }
  CHECK(ours.converged);
}

} // namespace

TEST_CASE("Gauss-Hermite rules integrate polynomials exactly") {
  const GaussHermiteRule one = gaussHermite(1);
  CHECK(one.nodes == std::vector<double>{0.0});
  CHECK(one.weights[0] == Approx(std::sqrt(std::numbers::pi)).epsilon(1e-15));
  for (const int n : {2, 5, 10, 25}) {
    const GaussHermiteRule rule = gaussHermite(n);
    // ∫ x^(2m) exp(−x²) dx = Γ(m + 1/2), exact for 2m ≤ 2n − 1.
    for (int m = 0; 2 * m <= 2 * n - 1; ++m) {
      double sum = 0.0;
      for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
        sum += rule.weights[k] * std::pow(rule.nodes[k], 2 * m);
      }
      INFO("n " << n << " m " << m);
      CHECK(sum == Approx(std::tgamma(m + 0.5)).epsilon(1e-12));
    }
  }
  // The two-point rule: ±1/√2 with weights √π / 2.
  const GaussHermiteRule two = gaussHermite(2);
  CHECK(two.nodes[1] == Approx(1.0 / std::numbers::sqrt2).epsilon(1e-15));
  CHECK(two.weights[0] == Approx(std::sqrt(std::numbers::pi) / 2.0).epsilon(1e-15));
}

TEST_CASE("a random-intercept logit GLMM equals glmer, Laplace and adaptive quadrature") {
  const Fixture f = fixture();
  const auto& cells = f.cells.at("three");
  const std::size_t n = subjectsOf(cells);
  REQUIRE(n == 24);
  compare(cells, {GlmmLink::Logit, false, 1, {}}, f.fits.at("three_logit_laplace"));
  compare(cells, {GlmmLink::Logit, false, 10, {}}, f.fits.at("three_logit_agq10"));
  const GlmmFit agq = fitGlmm(cells, n, {GlmmLink::Logit, false, 10, {}});
  CHECK(agq.trials == 24 * 3 * 40);
  CHECK(agq.parameters == 4);
  CHECK(agq.aic == Approx(agq.deviance + 8.0));
  // The intercept-only model, as glmer(correct ~ 1 + (1 | subject), nAGQ = 10).
  std::vector<GlmmCell> null = cells;
  for (GlmmCell& c : null) {
    c.x.resize(1);
  }
  const GlmmFit nullFit = fitGlmm(null, n, {GlmmLink::Logit, false, 10, {}});
  CHECK(nullFit.logLikelihood == Approx(f.fits.at("three_logit_agq10_null").logLik).epsilon(1e-9));
}

TEST_CASE("a random-intercept probit GLMM equals glmer") {
  const Fixture f = fixture();
  const auto& cells = f.cells.at("three");
  compare(cells, {GlmmLink::Probit, false, 1, {}}, f.fits.at("three_probit_laplace"));
  compare(cells, {GlmmLink::Probit, false, 7, {}}, f.fits.at("three_probit_agq7"));
}

TEST_CASE("a random-slope GLMM equals glmer's (1 + cond | subject)") {
  const Fixture f = fixture();
  const auto& cells = f.cells.at("slope");
  compare(cells, {GlmmLink::Logit, true, 1, {}}, f.fits.at("slope_logit_laplace"));
  const GlmmFit fit = fitGlmm(cells, subjectsOf(cells), {GlmmLink::Logit, true, 1, {}});
  REQUIRE(fit.covariance.size() == 2);
  CHECK_FALSE(fit.singular);
}

TEST_CASE("a GLMM on few trials per subject equals glmer") {
  const Fixture f = fixture();
  const auto& cells = f.cells.at("small");
  compare(cells, {GlmmLink::Logit, false, 5, {}}, f.fits.at("small_logit_agq5"));
}

TEST_CASE("the GLMM refuses what it cannot fit, naming why") {
  const std::vector<GlmmCell> one = {{0, {1.0}, 3, 5, {}}, {0, {1.0}, 2, 5, {}}};
  CHECK_THROWS_MATCHES(fitGlmm(one, 1, {}), DomainError,
                       Catch::Message("binomial GLMM: needs trials from at least two subjects"));
  const std::vector<GlmmCell> bad = {{0, {1.0}, 6, 5, {}}, {1, {1.0}, 2, 5, {}}};
  CHECK_THROWS_MATCHES(fitGlmm(bad, 2, {}), DomainError,
                       Catch::Message("binomial GLMM: a cell has 6 successes in 5 trials"));
  const std::vector<GlmmCell> fine = {{0, {1.0, 0.0}, 3, 5, {}}, {1, {1.0, 1.0}, 2, 5, {}}};
  CHECK_THROWS_MATCHES(fitGlmm(fine, 2, {GlmmLink::Logit, true, 3, {}}), DomainError,
                       Catch::Message("binomial GLMM: adaptive quadrature with more than one "
                                      "point needs a single random effect (random slopes take "
                                      "the Laplace approximation, as lme4)"));
  CHECK_THROWS_MATCHES(fitGlmm(fine, 2, {GlmmLink::Logit, false, 26, {}}), DomainError,
                       Catch::Message("binomial GLMM: 26 quadrature points; expected 1 (Laplace) "
                                      "to 25"));
  const std::vector<GlmmCell> collinear = {{0, {1.0, 1.0}, 3, 5, {}}, {1, {1.0, 1.0}, 2, 5, {}}};
  CHECK_THROWS_MATCHES(fitGlmm(collinear, 2, {}), DomainError,
                       Catch::Message("binomial GLMM: fixed-effects column 2 is a combination "
                                      "of the columns before it (an empty cell of an "
                                      "interaction, or factors that never vary apart): the model "
                                      "cannot tell them apart"));
  // Two columns that carry the same information (one display per display kind).
  const std::vector<GlmmCell> aliased = {{0, {1.0, 1.0, 1.0}, 3, 5, {}},
                                         {0, {1.0, 0.0, 0.0}, 2, 5, {}},
                                         {1, {1.0, 1.0, 1.0}, 4, 5, {}},
                                         {1, {1.0, 0.0, 0.0}, 1, 5, {}}};
  GlmmOptions named;
  named.columnNames = {"(Intercept)", "displayhv96", "display_kindlight-field"};
  CHECK_THROWS_MATCHES(fitGlmm(aliased, 2, named), DomainError,
                       Catch::Message("binomial GLMM: fixed-effects column "
                                      "'display_kindlight-field' is a combination of the columns "
                                      "before it (an empty cell of an interaction, or factors "
                                      "that never vary apart): the model cannot tell them apart"));
}

TEST_CASE("a condition at ceiling is flagged as quasi-separation, not hidden") {
  // Condition 2 is answered correctly by every subject on every trial: its coefficient runs
  // off towards +infinity, and the fit says so.
  std::vector<GlmmCell> cells;
  const double correct[4] = {6, 9, 7, 5};
  for (std::size_t s = 0; s < 4; ++s) {
    cells.push_back({s, {1.0, 0.0}, correct[s], 12, {}});
    cells.push_back({s, {1.0, 1.0}, 12, 12, {}});
  }
  const GlmmFit fit = fitGlmm(cells, 4, {GlmmLink::Logit, false, 5, {}});
  CHECK(fit.separation);
  CHECK(fit.beta[1] > 10.0);
}

TEST_CASE("a GLMM on cells of 3 to 200000 trials equals glmer") {
  // Stress: five orders of magnitude between cells, rates near 0.08 and 0.99.
  const Fixture f = fixture();
  compare(f.cells.at("big"), {GlmmLink::Logit, false, 10, {}}, f.fits.at("big_logit_agq10"));
}
