#include "depthcue/renderer/preintegration.hpp"

#include "depthcue/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace depthcue::renderer {

PreintegrationTable buildPreintegrationTable(const TransferFunctionTable& table,
                                             double segmentLength) {
  const std::size_t n = table.size();
  if (n < 2) {
    throw InputError(fmt::format("pre-integration: the transfer function table has {} entries "
                                 "(at least 2 needed)",
                                 n));
  }
  if (!(segmentLength > 0.0) || !std::isfinite(segmentLength)) {
    throw InputError(fmt::format("pre-integration: segment length {} must be > 0", segmentLength));
  }
  std::vector<double> tau(n);
  for (std::size_t i = 0; i < n; ++i) {
    tau[i] = -std::log(1.0 - std::clamp(static_cast<double>(table.rgba[i].a), 0.0, kMaxEntryAlpha));
  }
  // Prefix integrals over the entries, exact for piecewise-linear τ and c: ∫ of a linear
  // function by the trapezoid rule, ∫ of the product of two linear functions by
  // h · (τ0 c0 / 3 + (τ0 c1 + τ1 c0) / 6 + τ1 c1 / 3).
  const double h = 1.0 / static_cast<double>(n - 1);
  std::vector<double> prefixT(n, 0.0);
  std::vector<glm::dvec3> prefixK(n, glm::dvec3(0.0));
  for (std::size_t i = 1; i < n; ++i) {
    const double t0 = tau[i - 1];
    const double t1 = tau[i];
    const glm::dvec3 c0(table.rgba[i - 1]);
    const glm::dvec3 c1(table.rgba[i]);
    prefixT[i] = prefixT[i - 1] + 0.5 * h * (t0 + t1);
    prefixK[i] = prefixK[i - 1] + h * (t0 * c0 / 3.0 + (t0 * c1 + t1 * c0) / 6.0 + t1 * c1 / 3.0);
  }
  PreintegrationTable out;
  out.size = n;
  out.segmentLength = segmentLength;
  out.rgba.resize(n * n);
  for (std::size_t b = 0; b < n; ++b) {
    for (std::size_t f = 0; f < n; ++f) {
      double meanTau = 0.0;
      glm::dvec3 colour(0.0);
      if (f == b) {
        meanTau = tau[f];
        colour = glm::dvec3(table.rgba[f]);
      } else {
        const double ds = (static_cast<double>(b) - static_cast<double>(f)) * h;
        const double dT = prefixT[b] - prefixT[f];
        meanTau = dT / ds;
        colour = std::abs(dT) > 1e-300 ? (prefixK[b] - prefixK[f]) / dT : glm::dvec3(0.0);
      }
      const double alpha = 1.0 - std::exp(-segmentLength * meanTau);
      out.rgba[f + n * b] = glm::vec4(glm::dvec4(colour * alpha, alpha));
    }
  }
  return out;
}

} // namespace depthcue::renderer
