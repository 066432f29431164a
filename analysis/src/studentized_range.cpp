#include "depthcue/analysis/distributions.hpp"

#include "boost_call.hpp"
#include "depthcue/core/error.hpp"

#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <numbers>
#include <span>
#include <vector>

namespace depthcue::analysis {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Relative tolerance of each integral (over all its pieces); the nested error stays below it.
constexpr double kTolerance = 1e-13;
constexpr unsigned kMaxDepth = 12;

using Rule = boost::math::quadrature::gauss_kronrod<double, 31>;

// One Gauss-Kronrod pass over the finite [a, b], with its error estimate scaled to the
// interval: Boost reports the error of the rule on [-1, 1], so its own adaptive driver would
// refine narrow intervals far too much and wide ones too little.
template <typename F>
double kronrodPass(const F& f, double a, double b, double& error) {
  const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
  double unitError = 0.0;
  const double value =
      Rule::integrate([&](double x) { return f(mid + half * x); }, -1.0, 1.0, 0, 0.0, &unitError);
  error = half * unitError;
  return half * value;
}

// Bisects the finite [a, b] until each part's error is within its share of `absolute`.
template <typename F>
double refine(const F& f, double a, double b, double absolute, unsigned depth) {
  double error = 0.0;
  const double value = kronrodPass(f, a, b, error);
  if (error <= absolute || depth == 0) {
    return value;
  }
  const double mid = 0.5 * (a + b);
  return refine(f, a, mid, absolute / 2.0, depth - 1) +
         refine(f, mid, b, absolute / 2.0, depth - 1);
}

// f on [a, b] as an integrand on a finite interval: itself, or for an infinite end x = a +
// t / (1 - t) (x = b - t / (1 - t)) with t in [0, 1).
template <typename F>
struct FinitePiece {
  const F& f;
  double a, b;
  double low() const { return std::isinf(a) || std::isinf(b) ? 0.0 : a; }
  double high() const { return std::isinf(a) || std::isinf(b) ? 1.0 : b; }
  double operator()(double t) const {
    if (!std::isinf(a) && !std::isinf(b)) {
      return f(t);
    }
    const double u = 1.0 - t;
    if (u <= 0.0) {
      return 0.0;
    }
    return f(std::isinf(b) ? a + t / u : b - t / u) / (u * u);
  }
};

// The integral of f over consecutive pieces [points[i], points[i + 1]] to kTolerance relative
// to the whole: one Kronrod pass measures every piece and its error, and only the pieces whose
// error is too large for the whole are refined, to their share of the tolerance.
template <typename F>
double integratePieces(const F& f, std::span<const double> points) {
  const std::size_t pieces = points.size() - 1;
  std::vector<double> estimate(pieces, 0.0), error(pieces, 0.0);
  double total = 0.0;
  for (std::size_t i = 0; i < pieces; ++i) {
    if (points[i] < points[i + 1]) {
      const FinitePiece<F> piece{f, points[i], points[i + 1]};
      estimate[i] = kronrodPass(piece, piece.low(), piece.high(), error[i]);
      total += std::abs(estimate[i]);
    }
  }
  const double allowed = kTolerance * total / static_cast<double>(pieces);
  double sum = 0.0;
  for (std::size_t i = 0; i < pieces; ++i) {
    if (error[i] > allowed) {
      const FinitePiece<F> piece{f, points[i], points[i + 1]};
      estimate[i] = refine(piece, piece.low(), piece.high(), allowed, kMaxDepth);
    }
    sum += estimate[i];
  }
  return sum;
}

// The standard normal's P(Z < x) from erfc, so its lower tail keeps its digits.
double normalLower(double x) {
  return 0.5 * std::erfc(-x / std::numbers::sqrt2);
}

// P(range of k standard normals > w). With z the largest value, P(range <= w) is
// k * integral phi(z) (Phi(z) - Phi(z - w))^(k-1) dz and k * integral phi(z) Phi(z)^(k-1) dz
// is 1, so the tail is k * integral phi(z) [Phi(z)^(k-1) - (Phi(z) - Phi(z - w))^(k-1)] dz,
// where the bracket is computed as a^m (1 - (1 - d/a)^m) with d = Phi(z - w): no cancellation
// when the tail is tiny.
double rangeUpperP(double w, double k) {
  if (w <= 0.0) {
    return 1.0;
  }
  const double m = k - 1.0;
  auto integrand = [&](double z) {
    const double a = normalLower(z);
    if (a <= 0.0) {
      return 0.0;
    }
    const double dRatio = std::min(1.0, normalLower(z - w) / a); // Phi(z - w) from erfc
    const double bracket = std::pow(a, m) * -std::expm1(m * std::log1p(-dRatio));
    const double phi = std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi);
    return phi * bracket;
  };
  // Split where the integrand's mass sits: about the origin for small w, about w / 2 (the
  // midpoint of the range) when w is large and the tail tiny.
  const double points[] = {-kInf, std::min(0.0, w / 2.0), std::max(0.0, w / 2.0), w, kInf};
  return std::clamp(k * integratePieces(integrand, points), 0.0, 1.0);
}

void checkArguments(double groups, double df, const char* what) {
  if (!std::isfinite(groups) || groups < 2.0) {
    throw DomainError(fmt::format(
        "studentized range: {}: groups must be a finite number >= 2, got {}", what, groups));
  }
  if (std::isnan(df) || df <= 0.0) {
    throw DomainError(
        fmt::format("studentized range: {}: df must be > 0 (or inf), got {}", what, df));
  }
}

} // namespace

double studentizedRangeUpperP(double q, double groups, double df) {
  checkArguments(groups, df, "upper tail");
  if (std::isnan(q) || q < 0.0) {
    throw DomainError(fmt::format("studentized range: q must be >= 0, got {}", q));
  }
  if (q == 0.0) {
    return 1.0;
  }
  if (std::isinf(q)) {
    return 0.0;
  }
  if (std::isinf(df)) {
    return rangeUpperP(q, groups);
  }
  return detail::boostCall(
      fmt::format("studentized range: upper tail at q = {} with {} groups and df = {}", q, groups,
                  df),
      [&] {
        // S = sqrt(X / df) with X ~ chi-squared(df): its density is 2 df s f_X(df s^2).
        const boost::math::chi_squared_distribution<double> chi2(df);
        auto integrand = [&](double s) {
          if (s <= 0.0) {
            return 0.0;
          }
          const double density = 2.0 * df * s * boost::math::pdf(chi2, df * s * s);
          return density == 0.0 ? 0.0 : density * rangeUpperP(q * s, groups);
        };
        // S concentrates about its mode with spread 1 / sqrt(2 df). Pieces a few spreads wide,
        // denser near the mode, let one Kronrod pass resolve each however narrow the peak is
        // (df = 5000: spread 0.01); far to the left only a tiny p still has mass, where the
        // range tail grows faster than the density falls.
        const double mode = df > 1.0 ? std::sqrt((df - 1.0) / df) : 0.0;
        const double spread = 1.0 / std::sqrt(2.0 * df);
        std::vector<double> points{0.0};
        for (const double c : {-40.0, -32.0, -24.0, -18.0, -12.0, -8.0, -5.0, -3.0, -1.5, 0.0, 1.5,
                               3.0, 5.0, 8.0, 12.0}) {
          const double s = mode + c * spread;
          if (s > points.back()) {
            points.push_back(s);
          }
        }
        points.push_back(kInf);
        return std::clamp(integratePieces(integrand, points), 0.0, 1.0);
      });
}

double studentizedRangeQuantile(double p, double groups, double df) {
  checkArguments(groups, df, "quantile");
  if (!(p > 0.0 && p < 1.0)) {
    throw DomainError(fmt::format("studentized range: probability must be in (0, 1), got {}", p));
  }
  const double upper = 1.0 - p;
  // Root of log P(Q > q) - log(1 - p), which is smooth and monotone in q, bracketed by the
  // two-group quantile below (the range of more groups is wider) and the Bonferroni bound
  // above (sqrt 2 times the t quantile at (1 - p) over the pair count: never too small).
  auto f = [&](double q) {
    return std::log(studentizedRangeUpperP(q, groups, df)) - std::log(upper);
  };
  const double pairs = groups * (groups - 1.0) / 2.0;
  auto scaledT = [&](double tail) {
    const double probability = 1.0 - tail / 2.0;
    if (std::isinf(df)) {
      return std::numbers::sqrt2 *
             boost::math::quantile(boost::math::normal_distribution<double>(), probability);
    }
    return std::numbers::sqrt2 * studentTQuantile(probability, df);
  };
  double low = scaledT(upper);
  double high = scaledT(upper / pairs);
  // Rounding in either bound must not leave the root outside; widen until it is inside.
  double fLow = f(low), fHigh = f(high);
  for (int step = 0; fLow < 0.0 || fHigh > 0.0; ++step) {
    if (step == 64) {
      throw DomainError(
          fmt::format("studentized range: no quantile found at p = {} with {} groups and df = {}",
                      p, groups, df));
    }
    if (fLow < 0.0) {
      low /= 2.0;
      fLow = f(low);
    } else {
      high *= 1.5;
      fHigh = f(high);
    }
  }
  if (fLow == 0.0) {
    return low;
  }
  if (fHigh == 0.0) {
    return high;
  }
  std::uintmax_t iterations = 200;
  const auto bracket = boost::math::tools::toms748_solve(
      f, low, high, fLow, fHigh, boost::math::tools::eps_tolerance<double>(44), iterations);
  return 0.5 * (bracket.first + bracket.second);
}

} // namespace depthcue::analysis
