#include "depthcue/analysis/descriptives.hpp"

#include "depthcue/analysis/distributions.hpp"
#include "depthcue/core/error.hpp"
#include "shifted_sums.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace depthcue::analysis {

GroupDescriptives describe(const Group& group, double confidence) {
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw DomainError(
        fmt::format("descriptives: confidence must be in (0, 1), got {}", confidence));
  }
  const std::string label = detail::groupLabel(group, 0);
  if (group.values.empty()) {
    throw DomainError(fmt::format("descriptives: {} has no values", label));
  }
  for (double x : group.values) {
    if (!std::isfinite(x)) {
      throw DomainError(fmt::format("descriptives: {} has a non-finite value ({})", label, x));
    }
  }
  const double shift = group.values.front();
  const detail::ShiftedMoments m = detail::shiftedMoments(group.values, shift);
  GroupDescriptives d;
  d.name = group.name;
  d.n = m.n;
  d.mean = shift + m.mean;
  d.confidence = confidence;
  if (m.n >= 2) {
    const double n = static_cast<double>(m.n);
    const double sd = std::sqrt(m.ss / (n - 1.0));
    const double sem = sd / std::sqrt(n);
    const double q = studentTQuantile(0.5 + confidence / 2.0, n - 1.0);
    d.sd = sd;
    d.sem = sem;
    d.ciLow = d.mean - q * sem;
    d.ciHigh = d.mean + q * sem;
  }
  return d;
}

std::optional<double> median(std::vector<double> values) {
  if (values.empty()) {
    return std::nullopt;
  }
  const std::size_t m = values.size() / 2;
  std::sort(values.begin(), values.end());
  return values.size() % 2 == 1 ? values[m] : 0.5 * (values[m - 1] + values[m]);
}

} // namespace depthcue::analysis
