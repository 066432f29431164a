#include "depthcue/analysis/regression.hpp"

#include "depthcue/analysis/distributions.hpp"
#include "depthcue/core/error.hpp"

#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace depthcue::analysis {

LinearFit linearRegression(std::span<const double> x, std::span<const double> y,
                           double confidence) {
  if (x.size() != y.size()) {
    throw DomainError(
        fmt::format("linear regression: {} x values but {} y values", x.size(), y.size()));
  }
  if (x.size() < 3) {
    throw DomainError(fmt::format("linear regression: needs at least 3 points, has {}", x.size()));
  }
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw DomainError(fmt::format("linear regression: confidence {} is not in (0, 1)", confidence));
  }
  const std::size_t n = x.size();
  double meanX = 0.0, meanY = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) {
      throw DomainError(fmt::format("linear regression: point {} is not finite", i + 1));
    }
    meanX += x[i];
    meanY += y[i];
  }
  meanX /= static_cast<double>(n);
  meanY /= static_cast<double>(n);
  // Centred sums: the textbook Σxy − n·x̄·ȳ cancels catastrophically under a large offset.
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = x[i] - meanX;
    const double dy = y[i] - meanY;
    sxx += dx * dx;
    sxy += dx * dy;
    syy += dy * dy;
  }
  if (!(sxx > 0.0)) {
    throw DomainError("linear regression: every x is the same, so no slope can be fitted");
  }
  LinearFit fit;
  fit.n = n;
  fit.slope = sxy / sxx;
  fit.intercept = meanY - fit.slope * meanX;
  double sse = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = y[i] - (fit.intercept + fit.slope * x[i]);
    sse += r * r;
  }
  fit.df = static_cast<double>(n - 2);
  fit.residualSd = std::sqrt(sse / fit.df);
  fit.slopeSe = fit.residualSd / std::sqrt(sxx);
  // Every y the same: no variance to explain (R's summary.lm gives NaN with a warning).
  fit.rSquared = syy > 0.0 ? 1.0 - sse / syy : std::numeric_limits<double>::quiet_NaN();
  const double tCritical = studentTQuantile(0.5 + 0.5 * confidence, fit.df);
  fit.slopeCiLow = fit.slope - tCritical * fit.slopeSe;
  fit.slopeCiHigh = fit.slope + tCritical * fit.slopeSe;
  if (fit.slopeSe > 0.0) {
    fit.t = fit.slope / fit.slopeSe;
    fit.p = studentTTwoSidedP(fit.t, fit.df);
  } else {
    fit.t =
        fit.slope == 0.0 ? 0.0 : std::copysign(std::numeric_limits<double>::infinity(), fit.slope);
    fit.p = fit.slope == 0.0 ? 1.0 : 0.0;
  }
  return fit;
}

} // namespace depthcue::analysis
