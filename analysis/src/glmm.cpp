#include "depthcue/analysis/glmm.hpp"

#include "depthcue/analysis/optimize.hpp"
#include "depthcue/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <numbers>

namespace depthcue::analysis {

namespace {

constexpr const char* kModel = "binomial GLMM";
constexpr double kInf = std::numeric_limits<double>::infinity();

// lme4's isSingular tolerance: a relative-factor diagonal below it is a variance at 0.
constexpr double kSingularTheta = 1e-4;

// ---- Gauss–Hermite ---------------------------------------------------------------------

// The orthonormal Hermite polynomials (weight exp(−x²)) p_0 … p_n at x; p_n and the sum of
// p_k² for k < n (whose inverse is the Christoffel weight of a node).
struct HermiteValues {
  double pn = 0.0, pnMinus1 = 0.0, sumSquares = 0.0;
};

HermiteValues hermite(int n, double x) {
  HermiteValues h;
  double previous = 0.0;
  double current = std::pow(std::numbers::pi, -0.25);
  for (int k = 0; k < n; ++k) {
    h.sumSquares += current * current;
    const double next = std::sqrt(2.0 / (k + 1.0)) * x * current -
                        std::sqrt(static_cast<double>(k) / (k + 1.0)) * previous;
    previous = current;
    current = next;
  }
  h.pn = current;
  h.pnMinus1 = previous;
  return h;
}

// Eigenvalues of a small symmetric matrix by cyclic Jacobi rotations.
std::vector<double> symmetricEigenvalues(Matrix a) {
  const std::size_t n = a.size();
  for (int sweep = 0; sweep < 100; ++sweep) {
    double off = 0.0;
    for (std::size_t p = 0; p < n; ++p) {
      for (std::size_t q = p + 1; q < n; ++q) {
        off += a[p][q] * a[p][q];
      }
    }
    if (off < 1e-32) {
      break;
    }
    for (std::size_t p = 0; p < n; ++p) {
      for (std::size_t q = p + 1; q < n; ++q) {
        if (a[p][q] == 0.0) {
          continue;
        }
        const double tau = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
        const double t = (tau >= 0.0 ? 1.0 : -1.0) / (std::abs(tau) + std::sqrt(tau * tau + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0);
        const double s = t * c;
        for (std::size_t k = 0; k < n; ++k) {
          const double kp = a[k][p], kq = a[k][q];
          a[k][p] = c * kp - s * kq;
          a[k][q] = s * kp + c * kq;
        }
        for (std::size_t k = 0; k < n; ++k) {
          const double pk = a[p][k], qk = a[q][k];
          a[p][k] = c * pk - s * qk;
          a[q][k] = s * pk + c * qk;
        }
      }
    }
  }
  std::vector<double> values(n);
  for (std::size_t i = 0; i < n; ++i) {
    values[i] = a[i][i];
  }
  std::sort(values.begin(), values.end());
  return values;
}

// ---- the conditional log-likelihood of one cell ------------------------------------------

// log Φ(x), accurate in the far lower tail where Φ underflows.
double logNormalCdf(double x) {
  if (x > -30.0) {
    return std::log(0.5 * std::erfc(-x / std::numbers::sqrt2));
  }
  const double x2 = x * x;
  return -0.5 * x2 - std::log(-x) - 0.5 * std::log(2.0 * std::numbers::pi) +
         std::log1p(-1.0 / x2 + 3.0 / (x2 * x2));
}

// φ(x) / Φ(x), the inverse Mills ratio.
double millsRatio(double x) {
  return std::exp(-0.5 * x * x - 0.5 * std::log(2.0 * std::numbers::pi) - logNormalCdf(x));
}

// log(1 + exp(x)) without overflow.
double softplus(double x) {
  return x > 0.0 ? x + std::log1p(std::exp(-x)) : std::log1p(std::exp(x));
}

// ℓ(η) = k log μ + (n − k) log(1 − μ) and its first two derivatives in η.
// `fisher` is the expected information n (dμ/dη)² / (μ(1 − μ)), which equals −d2 for the
// canonical logit link; lme4's penalized IRLS weighs by it, so its Laplace determinant and
// its quadrature scale use it for probit too, and so do ours.
struct CellTerms {
  double value = 0.0, d1 = 0.0, d2 = 0.0, fisher = 0.0;
};

CellTerms cellTerms(GlmmLink link, double eta, double k, double n) {
  CellTerms t;
  if (link == GlmmLink::Logit) {
    t.value = -k * softplus(-eta) - (n - k) * softplus(eta);
    const double mu = 1.0 / (1.0 + std::exp(-eta));
    t.d1 = k - n * mu;
    t.d2 = -n * mu * (1.0 - mu);
    t.fisher = -t.d2;
  } else {
    const double up = millsRatio(eta), down = millsRatio(-eta);
    t.value = k * logNormalCdf(eta) + (n - k) * logNormalCdf(-eta);
    t.d1 = k * up - (n - k) * down;
    t.d2 = -k * up * (eta + up) - (n - k) * down * (down - eta);
    const double logDensity = -0.5 * eta * eta - 0.5 * std::log(2.0 * std::numbers::pi);
    t.fisher = n * std::exp(2.0 * logDensity - logNormalCdf(eta) - logNormalCdf(-eta));
  }
  return t;
}

// ---- the model ---------------------------------------------------------------------------

struct Model {
  const std::vector<GlmmCell>* cells = nullptr;
  std::vector<std::vector<std::size_t>> bySubject; // cell indices per subject
  std::size_t p = 0, d = 0;
  GlmmOptions options;
  GaussHermiteRule rule;

  std::size_t thetaCount() const { return d * (d + 1) / 2; }

  // Λ (d × d lower triangular) from θ by columns.
  Matrix lambda(std::span<const double> theta) const {
    Matrix l(d, std::vector<double>(d, 0.0));
    std::size_t t = 0;
    for (std::size_t c = 0; c < d; ++c) {
      for (std::size_t r = c; r < d; ++r) {
        l[r][c] = theta[t++];
      }
    }
    return l;
  }

  // The random-effects row z of a cell: (1), its own z, or its whole fixed row.
  std::span<const double> z(const GlmmCell& cell) const {
    return cell.z.empty() ? std::span<const double>(cell.x).first(d)
                          : std::span<const double>(cell.z);
  }

  // log ∫ exp(h(u)) du for one subject, h(u) = Σ ℓ(xβ + zᵀΛu) − uᵀu / 2 − (d/2) log 2π.
  double subjectLogIntegral(const std::vector<std::size_t>& members, std::span<const double> beta,
                            const Matrix& l) const {
    const std::vector<GlmmCell>& all = *cells;
    std::vector<double> fixedEta(members.size());
    std::vector<std::vector<double>> a(members.size(), std::vector<double>(d, 0.0)); // Λᵀz
    for (std::size_t m = 0; m < members.size(); ++m) {
      const GlmmCell& cell = all[members[m]];
      for (std::size_t j = 0; j < p; ++j) {
        fixedEta[m] += cell.x[j] * beta[j];
      }
      const auto zc = z(cell);
      for (std::size_t c = 0; c < d; ++c) {
        for (std::size_t r = c; r < d; ++r) {
          a[m][c] += zc[r] * l[r][c];
        }
      }
    }
    const double halfLog2Pi = 0.5 * std::log(2.0 * std::numbers::pi);
    const auto h = [&](const std::vector<double>& u, std::vector<double>* g, Matrix* hess) {
      double value = 0.0;
      if (g) {
        g->assign(d, 0.0);
        hess->assign(d, std::vector<double>(d, 0.0));
      }
      for (std::size_t m = 0; m < members.size(); ++m) {
        const GlmmCell& cell = all[members[m]];
        double eta = fixedEta[m];
        for (std::size_t c = 0; c < d; ++c) {
          eta += a[m][c] * u[c];
        }
        const CellTerms t = cellTerms(options.link, eta, cell.successes, cell.trials);
        value += t.value;
        if (g) {
          for (std::size_t r = 0; r < d; ++r) {
            (*g)[r] += t.d1 * a[m][r];
            for (std::size_t c = 0; c < d; ++c) {
              (*hess)[r][c] += t.d2 * a[m][r] * a[m][c];
            }
          }
        }
      }
      for (std::size_t c = 0; c < d; ++c) {
        value -= 0.5 * u[c] * u[c];
        if (g) {
          (*g)[c] -= u[c];
          (*hess)[c][c] -= 1.0;
        }
      }
      return value - static_cast<double>(d) * halfLog2Pi;
    };

    // The mode: h is strictly concave (ℓ is concave in η for both links), so Newton with
    // step halving converges from 0.
    std::vector<double> u(d, 0.0), g, step;
    Matrix hess;
    double value = h(u, &g, &hess);
    for (int iteration = 0; iteration < 100; ++iteration) {
      Matrix negative = hess;
      for (auto& row : negative) {
        for (double& v : row) {
          v = -v;
        }
      }
      step = g;
      if (!choleskySolve(negative, step)) {
        break;
      }
      double size = 0.0;
      for (std::size_t c = 0; c < d; ++c) {
        size = std::max(size, std::abs(step[c]));
      }
      double scale = 1.0;
      std::vector<double> trial(d);
      double trialValue = -kInf;
      for (int halving = 0; halving < 60; ++halving, scale *= 0.5) {
        for (std::size_t c = 0; c < d; ++c) {
          trial[c] = u[c] + scale * step[c];
        }
        trialValue = h(trial, nullptr, nullptr);
        if (trialValue >= value) {
          break;
        }
      }
      if (!(trialValue >= value)) {
        break;
      }
      u = trial;
      value = h(u, &g, &hess);
      if (size * scale < 1e-13 * (1.0 + std::abs(u[0]))) {
        break;
      }
    }
    // The curvature at the mode, by the expected information (see CellTerms).
    Matrix negative(d, std::vector<double>(d, 0.0));
    for (std::size_t m = 0; m < members.size(); ++m) {
      const GlmmCell& cell = all[members[m]];
      double eta = fixedEta[m];
      for (std::size_t c = 0; c < d; ++c) {
        eta += a[m][c] * u[c];
      }
      const double w = cellTerms(options.link, eta, cell.successes, cell.trials).fisher;
      for (std::size_t r = 0; r < d; ++r) {
        for (std::size_t c = 0; c < d; ++c) {
          negative[r][c] += w * a[m][r] * a[m][c];
        }
      }
    }
    for (std::size_t c = 0; c < d; ++c) {
      negative[c][c] += 1.0;
    }
    if (options.quadraturePoints == 1 || d > 1) {
      // Laplace: h(û) + (d/2) log 2π − ½ log det(−H), det by the Cholesky pivots.
      double logDet = 0.0;
      Matrix c = negative;
      for (std::size_t j = 0; j < d; ++j) {
        for (std::size_t k = 0; k < j; ++k) {
          c[j][j] -= c[j][k] * c[j][k];
        }
        const double pivot = std::sqrt(c[j][j]);
        logDet += 2.0 * std::log(pivot);
        for (std::size_t i = j + 1; i < d; ++i) {
          for (std::size_t k = 0; k < j; ++k) {
            c[i][j] -= c[i][k] * c[j][k];
          }
          c[i][j] /= pivot;
        }
      }
      return value + static_cast<double>(d) * halfLog2Pi - 0.5 * logDet;
    }
    // Adaptive Gauss–Hermite: nodes û + √2 s x_k, s = (−h''(û))^(−1/2).
    const double s = 1.0 / std::sqrt(negative[0][0]);
    std::vector<double> terms(rule.nodes.size());
    double largest = -kInf;
    std::vector<double> at(1);
    for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
      at[0] = u[0] + std::numbers::sqrt2 * s * rule.nodes[k];
      terms[k] =
          std::log(rule.weights[k]) + rule.nodes[k] * rule.nodes[k] + h(at, nullptr, nullptr);
      largest = std::max(largest, terms[k]);
    }
    double sum = 0.0;
    for (const double t : terms) {
      sum += std::exp(t - largest);
    }
    return std::log(std::numbers::sqrt2 * s) + largest + std::log(sum);
  }

  // −2 log L at (θ, β), the parameters in that order.
  double deviance(std::span<const double> params) const {
    const auto theta = params.first(thetaCount());
    const auto beta = params.subspan(thetaCount());
    const Matrix l = lambda(theta);
    double logL = 0.0;
    for (const auto& members : bySubject) {
      if (!members.empty()) {
        logL += subjectLogIntegral(members, beta, l);
      }
    }
    return std::isfinite(logL) ? -2.0 * logL : kInf;
  }
};

// β of the ordinary GLM (no random effects) by Newton; DomainError where XᵀWX is singular.
std::vector<double> glmStart(const std::vector<GlmmCell>& cells, std::size_t p, GlmmLink link) {
  std::vector<double> beta(p, 0.0);
  for (int iteration = 0; iteration < 100; ++iteration) {
    std::vector<double> g(p, 0.0);
    Matrix info(p, std::vector<double>(p, 0.0));
    for (const GlmmCell& cell : cells) {
      double eta = 0.0;
      for (std::size_t j = 0; j < p; ++j) {
        eta += cell.x[j] * beta[j];
      }
      // Keep the start finite where a cell is all correct or all wrong.
      const double n = cell.trials + 1.0;
      const double k = cell.successes + 0.5;
      const CellTerms t = cellTerms(link, eta, k, n);
      for (std::size_t r = 0; r < p; ++r) {
        g[r] += t.d1 * cell.x[r];
        for (std::size_t c = 0; c < p; ++c) {
          info[r][c] -= t.d2 * cell.x[r] * cell.x[c];
        }
      }
    }
    std::vector<double> step = g;
    if (!choleskySolve(info, step)) {
      throw DomainError(fmt::format("{}: the fixed-effects design is rank-deficient (a column "
                                    "is a combination of the others, or no trial has it)",
                                    kModel));
    }
    double size = 0.0;
    for (std::size_t j = 0; j < p; ++j) {
      beta[j] += step[j];
      size = std::max(size, std::abs(step[j]));
    }
    if (size < 1e-10) {
      break;
    }
  }
  return beta;
}

// Central-difference gradient and Hessian of f at x, steps relative to each coordinate.
NewtonPoint numericPoint(const std::function<double(std::span<const double>)>& f,
                         std::span<const double> x0, double relativeStep) {
  const std::size_t n = x0.size();
  std::vector<double> x(x0.begin(), x0.end()), h(n);
  for (std::size_t i = 0; i < n; ++i) {
    h[i] = relativeStep * std::max(1.0, std::abs(x[i]));
  }
  NewtonPoint pt;
  pt.value = f(x);
  pt.gradient.assign(n, 0.0);
  pt.hessian.assign(n, std::vector<double>(n, 0.0));
  const auto at = [&](std::size_t i, double di, std::size_t j, double dj) {
    std::vector<double> y = x;
    y[i] += di;
    y[j] += dj;
    return f(y);
  };
  for (std::size_t i = 0; i < n; ++i) {
    const double plus = at(i, h[i], i, 0.0), minus = at(i, -h[i], i, 0.0);
    pt.gradient[i] = (plus - minus) / (2.0 * h[i]);
    pt.hessian[i][i] = (plus - 2.0 * pt.value + minus) / (h[i] * h[i]);
    for (std::size_t j = 0; j < i; ++j) {
      const double v = (at(i, h[i], j, h[j]) - at(i, h[i], j, -h[j]) - at(i, -h[i], j, h[j]) +
                        at(i, -h[i], j, -h[j])) /
                       (4.0 * h[i] * h[j]);
      pt.hessian[i][j] = pt.hessian[j][i] = v;
    }
  }
  return pt;
}

// The inverse of a small symmetric positive-definite matrix, or none.
std::optional<Matrix> inverse(const Matrix& a) {
  const std::size_t n = a.size();
  Matrix out(n, std::vector<double>(n, 0.0));
  for (std::size_t c = 0; c < n; ++c) {
    std::vector<double> e(n, 0.0);
    e[c] = 1.0;
    if (!choleskySolve(a, e)) {
      return std::nullopt;
    }
    for (std::size_t r = 0; r < n; ++r) {
      out[r][c] = e[r];
    }
  }
  return out;
}

// The fixed-effects columns must be linearly independent: Gram–Schmidt (modified, twice) on
// the cells' rows, a column whose remainder is below 1e-9 of its length being a combination
// of the columns before it (an empty interaction cell, or two factors that never vary apart).
void checkRank(const std::vector<GlmmCell>& cells, const GlmmOptions& options) {
  const std::size_t p = cells.front().x.size();
  std::vector<std::vector<double>> basis;
  for (std::size_t j = 0; j < p; ++j) {
    std::vector<double> col(cells.size());
    double norm = 0.0;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      col[c] = cells[c].x[j];
      norm += col[c] * col[c];
    }
    norm = std::sqrt(norm);
    for (int pass = 0; pass < 2; ++pass) {
      for (const auto& q : basis) {
        double dot = 0.0;
        for (std::size_t c = 0; c < cells.size(); ++c) {
          dot += q[c] * col[c];
        }
        for (std::size_t c = 0; c < cells.size(); ++c) {
          col[c] -= dot * q[c];
        }
      }
    }
    double rest = 0.0;
    for (const double v : col) {
      rest += v * v;
    }
    rest = std::sqrt(rest);
    if (!(rest > 1e-9 * norm)) {
      const std::string name = j < options.columnNames.size()
                                   ? fmt::format("'{}'", options.columnNames[j])
                                   : fmt::format("{}", j + 1);
      throw DomainError(fmt::format("{}: fixed-effects column {} is a combination of the "
                                    "columns before it (an empty cell of an interaction, or "
                                    "factors that never vary apart): the model cannot tell "
                                    "them apart",
                                    kModel, name));
    }
    for (double& v : col) {
      v /= rest;
    }
    basis.push_back(std::move(col));
  }
}

void validate(const std::vector<GlmmCell>& cells, std::size_t subjects,
              const GlmmOptions& options) {
  if (cells.empty()) {
    throw DomainError(fmt::format("{}: no trials", kModel));
  }
  const std::size_t p = cells.front().x.size();
  if (p == 0) {
    throw DomainError(fmt::format("{}: a fixed-effects row is empty", kModel));
  }
  std::vector<bool> seen(subjects, false);
  for (const GlmmCell& cell : cells) {
    if (cell.x.size() != p) {
      throw DomainError(
          fmt::format("{}: fixed-effects rows of {} and {} columns", kModel, p, cell.x.size()));
    }
    if (options.randomSlopes &&
        (cell.z.size() != cells.front().z.size() || (!cell.z.empty() && cell.z.front() != 1.0))) {
      throw DomainError(fmt::format("{}: random-effects rows of {} and {} columns, or without "
                                    "the intercept's 1",
                                    kModel, cells.front().z.size(), cell.z.size()));
    }
    if (cell.x.front() != 1.0) {
      throw DomainError(fmt::format("{}: the first fixed-effects column must be the "
                                    "intercept's 1",
                                    kModel));
    }
    if (!(cell.trials > 0.0) || !(cell.successes >= 0.0) || cell.successes > cell.trials) {
      throw DomainError(fmt::format("{}: a cell has {} successes in {} trials", kModel,
                                    cell.successes, cell.trials));
    }
    if (cell.subject >= subjects) {
      throw DomainError(
          fmt::format("{}: subject index {} past the {} subjects", kModel, cell.subject, subjects));
    }
    seen[cell.subject] = true;
  }
  if (std::count(seen.begin(), seen.end(), true) < 2) {
    throw DomainError(fmt::format("{}: needs trials from at least two subjects", kModel));
  }
  if (options.quadraturePoints < 1 || options.quadraturePoints > 25) {
    throw DomainError(fmt::format("{}: {} quadrature points; expected 1 (Laplace) to 25", kModel,
                                  options.quadraturePoints));
  }
  if (options.quadraturePoints > 1 && options.randomSlopes) {
    throw DomainError(fmt::format("{}: adaptive quadrature with more than one point needs a "
                                  "single random effect (random slopes take the Laplace "
                                  "approximation, as lme4)",
                                  kModel));
  }
}

} // namespace

GaussHermiteRule gaussHermite(int n) {
  if (n < 1 || n > 100) {
    throw DomainError(fmt::format("Gauss-Hermite rule: {} points; expected 1 to 100", n));
  }
  const auto size = static_cast<std::size_t>(n);
  Matrix jacobi(size, std::vector<double>(size, 0.0));
  for (std::size_t k = 1; k < size; ++k) {
    jacobi[k][k - 1] = jacobi[k - 1][k] = std::sqrt(static_cast<double>(k) / 2.0);
  }
  GaussHermiteRule rule;
  rule.nodes = symmetricEigenvalues(jacobi);
  // Polish each node by Newton on p_n (p_n' = √(2n) p_(n−1)) and take its Christoffel
  // weight 1 / Σ p_k², which keeps the tiny outer weights to full relative precision.
  for (double& x : rule.nodes) {
    for (int iteration = 0; iteration < 5; ++iteration) {
      const HermiteValues v = hermite(n, x);
      x -= v.pn / (std::sqrt(2.0 * n) * v.pnMinus1);
    }
    rule.weights.push_back(1.0 / hermite(n, x).sumSquares);
  }
  if (n % 2 == 1) {
    rule.nodes[size / 2] = 0.0; // the middle node is 0 exactly
  }
  return rule;
}

namespace {

Model modelOf(const std::vector<GlmmCell>& cells, std::size_t subjects,
              const GlmmOptions& options) {
  validate(cells, subjects, options);
  Model model;
  model.cells = &cells;
  model.p = cells.front().x.size();
  model.d = !options.randomSlopes ? 1 : cells.front().z.empty() ? model.p : cells.front().z.size();
  model.options = options;
  model.rule = gaussHermite(options.quadraturePoints);
  model.bySubject.assign(subjects, {});
  for (std::size_t i = 0; i < cells.size(); ++i) {
    model.bySubject[cells[i].subject].push_back(i);
  }
  return model;
}

} // namespace

double glmmLogLikelihood(const std::vector<GlmmCell>& cells, std::size_t subjects,
                         const GlmmOptions& options, const std::vector<double>& theta,
                         const std::vector<double>& beta) {
  const Model model = modelOf(cells, subjects, options);
  if (theta.size() != model.thetaCount() || beta.size() != model.p) {
    throw DomainError(fmt::format("{}: {} theta and {} beta values where the model has {} and {}",
                                  kModel, theta.size(), beta.size(), model.thetaCount(), model.p));
  }
  std::vector<double> x = theta;
  x.insert(x.end(), beta.begin(), beta.end());
  return -0.5 * model.deviance(x);
}

GlmmFit fitGlmm(const std::vector<GlmmCell>& cells, std::size_t subjects,
                const GlmmOptions& options) {
  const Model model = modelOf(cells, subjects, options);
  const std::size_t nTheta = model.thetaCount();
  const std::size_t n = nTheta + model.p;

  // Start: lme4's θ (Λ = I) and the GLM's β.
  std::vector<double> start(n, 0.0);
  for (std::size_t c = 0, t = 0; c < model.d; ++c) {
    for (std::size_t r = c; r < model.d; ++r, ++t) {
      start[t] = r == c ? 1.0 : 0.0;
    }
  }
  checkRank(cells, options);
  const std::vector<double> beta0 = glmStart(cells, model.p, options.link);
  std::copy(beta0.begin(), beta0.end(), start.begin() + static_cast<std::ptrdiff_t>(nTheta));

  GlmmFit fit;
  const auto objective = [&](std::span<const double> x) {
    ++fit.evaluations;
    return model.deviance(x);
  };
  std::vector<double> steps(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    steps[i] = i < nTheta ? 0.25 : 0.1 * std::max(1.0, std::abs(start[i]));
  }
  NelderMeadOptions nm;
  nm.maxIterations = 20000;
  nm.fTolerance = 1e-11;
  nm.xTolerance = 1e-8;
  const NelderMeadResult coarse = nelderMead(objective, start, steps, nm);

  // Newton polish with central differences; the likelihood depends on Λ's columns only up
  // to sign, so no bound is needed.
  Box box;
  box.low.assign(n, -kInf);
  box.high.assign(n, kInf);
  box.free.assign(n, true);
  const auto point = [&](std::span<const double> at) { return numericPoint(objective, at, 1e-3); };
  const BoundedNewtonResult polished = boundedNewton(point, coarse.x, box, 50);
  std::vector<double> x = polished.at.value <= coarse.value ? polished.x : coarse.x;

  // Λ's columns with a non-negative diagonal, as lme4 reports θ.
  Matrix l = model.lambda(std::span<const double>(x).first(nTheta));
  for (std::size_t c = 0; c < model.d; ++c) {
    if (l[c][c] < 0.0) {
      for (std::size_t r = c; r < model.d; ++r) {
        l[r][c] = -l[r][c];
      }
    }
  }
  const auto store = [&](const Matrix& from, std::vector<double>& to) {
    for (std::size_t c = 0, t = 0; c < model.d; ++c) {
      for (std::size_t r = c; r < model.d; ++r, ++t) {
        to[t] = from[r][c];
      }
    }
  };
  store(l, x);
  // A variance the optimiser left at 1e-8 or so is 0 (its last digits are the path's, not
  // the data's): put it there where that costs no likelihood, as lme4's bounded optimiser
  // does.
  Matrix snapped = l;
  bool anySnapped = false;
  for (std::size_t c = 0; c < model.d; ++c) {
    if (snapped[c][c] != 0.0 && snapped[c][c] < 1e-6) {
      snapped[c][c] = 0.0;
      anySnapped = true;
    }
  }
  if (anySnapped) {
    std::vector<double> y = x;
    store(snapped, y);
    if (model.deviance(y) <= model.deviance(x) + 1e-9) {
      x = y;
      l = snapped;
    }
  }
  fit.theta.assign(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(nTheta));
  fit.beta.assign(x.begin() + static_cast<std::ptrdiff_t>(nTheta), x.end());
  fit.covariance.assign(model.d, std::vector<double>(model.d, 0.0));
  for (std::size_t r = 0; r < model.d; ++r) {
    for (std::size_t c = 0; c < model.d; ++c) {
      for (std::size_t k = 0; k < model.d; ++k) {
        fit.covariance[r][c] += l[r][k] * l[c][k];
      }
    }
    fit.singular = fit.singular || l[r][r] < kSingularTheta;
  }
  fit.deviance = model.deviance(x);
  fit.logLikelihood = -0.5 * fit.deviance;
  fit.parameters = n;
  for (const GlmmCell& cell : cells) {
    fit.trials += cell.trials;
  }
  fit.subjects =
      static_cast<std::size_t>(std::count_if(model.bySubject.begin(), model.bySubject.end(),
                                             [](const auto& members) { return !members.empty(); }));
  fit.aic = fit.deviance + 2.0 * static_cast<double>(n);
  fit.bic = fit.deviance + static_cast<double>(n) * std::log(fit.trials);

  // Standard errors from the Hessian of −log L = deviance / 2.
  // Steps of 1e-3: the deviance carries rounding noise near 1e-10 (each subject's mode is
  // found to about 1e-13), which 1e-4 steps would amplify to 0.2 % in the SEs; the
  // truncation error at 1e-3 is about 1e-7 relative (checked against numDeriv's
  // Richardson-extrapolated Hessian of lme4's own deviance, tests/analysis/data/glmm.R).
  const NewtonPoint at = numericPoint(objective, x, 1e-3);
  double gradientSize = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    gradientSize = std::max(gradientSize, std::abs(at.gradient[i]));
  }
  // The deviance's rounding noise grows with it (huge counts), and so does this bound.
  fit.converged = gradientSize < 1e-3 + 1e-9 * std::abs(fit.deviance) &&
                  (coarse.converged || polished.smallStep || polished.lastStep < 1e-8);
  Matrix half(n, std::vector<double>(n));
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      half[i][j] = 0.5 * at.hessian[i][j];
    }
  }
  std::optional<Matrix> vcov;
  std::size_t offset = nTheta;
  if (!fit.singular) {
    vcov = inverse(half);
    if (!vcov) {
      // Not a variance at 0: the optimum is not a proper maximum (or not found).
      fit.hessianPositiveDefinite = false;
      fit.converged = false;
    }
  } else {
    // A variance at 0: θ is on its boundary, where the Hessian in θ says nothing; β alone.
    Matrix betaBlock(model.p, std::vector<double>(model.p));
    for (std::size_t i = 0; i < model.p; ++i) {
      for (std::size_t j = 0; j < model.p; ++j) {
        betaBlock[i][j] = half[nTheta + i][nTheta + j];
      }
    }
    vcov = inverse(betaBlock);
    offset = 0;
    fit.hessianPositiveDefinite = vcov.has_value();
  }
  for (std::size_t j = 0; j < model.p; ++j) {
    const double se = vcov ? std::sqrt((*vcov)[offset + j][offset + j])
                           : std::numeric_limits<double>::quiet_NaN();
    fit.se.push_back(se);
    fit.z.push_back(fit.beta[j] / se);
    fit.p.push_back(std::erfc(std::abs(fit.beta[j] / se) / std::numbers::sqrt2));
  }
  for (std::size_t j = 0; j < model.p; ++j) {
    fit.separation = fit.separation || std::abs(fit.beta[j]) > 10.0;
  }
  return fit;
}

} // namespace depthcue::analysis
