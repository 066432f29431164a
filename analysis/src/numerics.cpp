#include "depthcue/analysis/numerics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace depthcue::analysis {

bool choleskySolve(Matrix a, std::vector<double>& b) {
  const std::size_t n = b.size();
  for (std::size_t j = 0; j < n; ++j) {
    double d = a[j][j];
    for (std::size_t k = 0; k < j; ++k) {
      d -= a[j][k] * a[j][k];
    }
    if (!(d > 0.0)) {
      return false;
    }
    a[j][j] = std::sqrt(d);
    for (std::size_t i = j + 1; i < n; ++i) {
      double v = a[i][j];
      for (std::size_t k = 0; k < j; ++k) {
        v -= a[i][k] * a[j][k];
      }
      a[i][j] = v / a[j][j];
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < i; ++k) {
      b[i] -= a[i][k] * b[k];
    }
    b[i] /= a[i][i];
  }
  for (std::size_t i = n; i-- > 0;) {
    for (std::size_t k = i + 1; k < n; ++k) {
      b[i] -= a[k][i] * b[k];
    }
    b[i] /= a[i][i];
  }
  return true;
}

double quantileType7(std::vector<double> values, double probability) {
  std::sort(values.begin(), values.end());
  const double h = static_cast<double>(values.size() - 1) * probability;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= values.size()) {
    return values.back();
  }
  return values[lo] + (h - static_cast<double>(lo)) * (values[lo + 1] - values[lo]);
}

double logit(double t) {
  return std::log(t) - std::log1p(-t);
}

double logistic(double w) {
  return 1.0 / (1.0 + std::exp(-w));
}

namespace {

double normOver(const std::vector<double>& v, const std::vector<std::size_t>& indices) {
  double sum = 0.0;
  for (std::size_t i : indices) {
    sum += v[i] * v[i];
  }
  return std::sqrt(sum);
}

// Puts each free parameter within eps of a bound its gradient pushes against onto the
// bound; eps shrinks with the projected-gradient step, so an optimum just inside the box is
// not mistaken for one on its edge. Returns the parameters left to move; `snapped` says
// whether any moved.
std::vector<std::size_t> holdAtBounds(std::vector<double>& p, const NewtonPoint& e, const Box& box,
                                      bool& snapped) {
  const std::size_t dim = p.size();
  double projectedStep = 0.0;
  for (std::size_t i = 0; i < dim; ++i) {
    if (box.free[i]) {
      const double moved = p[i] - std::clamp(p[i] - e.gradient[i], box.low[i], box.high[i]);
      projectedStep += moved * moved;
    }
  }
  projectedStep = std::sqrt(projectedStep);
  snapped = false;
  std::vector<std::size_t> active;
  for (std::size_t i = 0; i < dim; ++i) {
    if (!box.free[i]) {
      continue;
    }
    const double eps = std::min(1e-4 * (box.high[i] - box.low[i]), projectedStep);
    if (p[i] - box.low[i] <= eps && e.gradient[i] > 0.0) {
      snapped = snapped || p[i] != box.low[i];
      p[i] = box.low[i];
    } else if (box.high[i] - p[i] <= eps && e.gradient[i] < 0.0) {
      snapped = snapped || p[i] != box.high[i];
      p[i] = box.high[i];
    } else {
      active.push_back(i);
    }
  }
  return active;
}

// The Newton direction on the active parameters, Levenberg-damped until the Cholesky solve
// succeeds; empty when no damping helped. `undamped` says whether none was needed.
std::vector<double> newtonDirection(const NewtonPoint& e, const std::vector<std::size_t>& active,
                                    bool& undamped) {
  const std::size_t n = active.size();
  Matrix h(n, std::vector<double>(n));
  double maxDiagonal = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      h[i][j] = e.hessian[active[i]][active[j]];
    }
    maxDiagonal = std::max(maxDiagonal, std::abs(h[i][i]));
  }
  std::vector<double> d;
  double damping = 0.0;
  for (int attempt = 0; attempt < 60; ++attempt) {
    auto damped = h;
    for (std::size_t i = 0; i < n; ++i) {
      damped[i][i] += damping;
    }
    d.assign(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      d[i] = -e.gradient[active[i]];
    }
    if (choleskySolve(damped, d)) {
      break;
    }
    damping = damping == 0.0 ? std::max(1e-10 * maxDiagonal, 1e-12) : damping * 10.0;
    d.clear();
  }
  undamped = damping == 0.0 && !d.empty();
  return d;
}

} // namespace

BoundedNewtonResult boundedNewton(const std::function<NewtonPoint(std::span<const double>)>& f,
                                  std::vector<double> start, const Box& box, int maxIterations) {
  BoundedNewtonResult result;
  const std::size_t dim = start.size();
  std::vector<double> p = std::move(start);
  NewtonPoint e = f(p);
  result.lastStep = std::numeric_limits<double>::infinity();
  for (int iteration = 0; iteration < maxIterations; ++iteration) {
    ++result.iterations;
    bool snapped = false;
    result.active = holdAtBounds(p, e, box, snapped);
    if (snapped) {
      e = f(p);
    }
    if (result.active.empty()) {
      result.positiveDefinite = true;
      result.smallStep = true;
      break;
    }
    const std::vector<std::size_t>& active = result.active;
    const std::vector<double> d = newtonDirection(e, active, result.positiveDefinite);
    if (d.empty()) {
      break;
    }
    // A (damped) Newton direction descends; truncate it where it would leave the box, so
    // the parameter that limits it lands exactly on its bound.
    std::vector<double> newton(dim, 0.0);
    double reach = 1.0;
    for (std::size_t i = 0; i < active.size(); ++i) {
      const std::size_t k = active[i];
      newton[k] = d[i];
      if (p[k] + d[i] < box.low[k]) {
        reach = std::min(reach, (box.low[k] - p[k]) / d[i]);
      } else if (p[k] + d[i] > box.high[k]) {
        reach = std::min(reach, (box.high[k] - p[k]) / d[i]);
      }
    }
    result.lastStep = 0.0;
    for (std::size_t k = 0; k < dim; ++k) {
      newton[k] *= reach;
      result.lastStep = std::max(result.lastStep, std::abs(newton[k]) / (1.0 + std::abs(p[k])));
    }
    const double gradientNorm = normOver(e.gradient, active);
    bool accepted = false;
    double t = 1.0;
    std::vector<double> candidate = p;
    NewtonPoint ce;
    for (int halving = 0; halving < 60; ++halving, t *= 0.5) {
      for (std::size_t k = 0; k < dim; ++k) {
        candidate[k] = std::clamp(p[k] + t * newton[k], box.low[k], box.high[k]);
      }
      ce = f(candidate);
      if (ce.value < e.value) {
        accepted = true;
        break;
      }
      // Near the optimum the objective changes below its rounding; an undamped full step
      // is then judged by the gradient it leaves instead.
      if (halving == 0 && result.positiveDefinite && reach == 1.0 &&
          normOver(ce.gradient, active) < gradientNorm &&
          ce.value <= e.value + 1e-13 * (1.0 + std::abs(e.value))) {
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      result.smallStep = true; // no decrease left in floating point
      break;
    }
    double largest = 0.0;
    for (std::size_t i = 0; i < dim; ++i) {
      largest = std::max(largest, std::abs(candidate[i] - p[i]) / (1.0 + std::abs(p[i])));
    }
    p = candidate;
    e = ce;
    if (largest < 1e-14) {
      result.smallStep = true;
      break;
    }
  }
  result.x = std::move(p);
  result.at = std::move(e);
  return result;
}

} // namespace depthcue::analysis
