#include "shifted_sums.hpp"

#include "depthcue/core/error.hpp"

#include <fmt/format.h>

namespace depthcue::analysis::detail {

ShiftedMoments shiftedMoments(std::span<const double> values, double shift) {
  ShiftedMoments m;
  m.n = values.size();
  if (m.n == 0) {
    return m;
  }
  const double n = static_cast<double>(m.n);
  CompensatedSum sum;
  for (double x : values) {
    sum.add(x - shift);
  }
  m.mean = sum.value() / n;
  // Second pass: the residuals' mean corrects the rounding of the first mean.
  CompensatedSum residual;
  for (double x : values) {
    residual.add((x - shift) - m.mean);
  }
  m.mean += residual.value() / n;
  CompensatedSum squares;
  for (double x : values) {
    const double d = (x - shift) - m.mean;
    squares.add(d * d);
  }
  m.ss = squares.value();
  return m;
}

std::string groupLabel(const Group& group, std::size_t index) {
  if (group.name.empty()) {
    return fmt::format("group {}", index + 1);
  }
  return fmt::format("group '{}'", group.name);
}

void checkGroups(std::span<const Group> groups, const std::string& test) {
  if (groups.size() < 2) {
    throw DomainError(fmt::format("{}: needs at least two groups, got {}", test, groups.size()));
  }
  for (std::size_t i = 0; i < groups.size(); ++i) {
    if (groups[i].values.empty()) {
      throw DomainError(fmt::format("{}: {} has no values", test, groupLabel(groups[i], i)));
    }
    for (double x : groups[i].values) {
      if (!std::isfinite(x)) {
        throw DomainError(
            fmt::format("{}: {} has a non-finite value ({})", test, groupLabel(groups[i], i), x));
      }
    }
  }
}

Decomposition decompose(std::span<const Group> groups) {
  Decomposition d;
  d.k = groups.size();
  const double shift = groups.front().values.front();
  std::vector<ShiftedMoments> moments;
  moments.reserve(groups.size());
  CompensatedSum within;
  for (const Group& g : groups) {
    moments.push_back(shiftedMoments(g.values, shift));
    d.total += g.values.size();
    within.add(moments.back().ss);
  }
  // Grand mean relative to the first group's mean, so equal group means give exactly
  // ssBetween = 0 (F = 0, p = 1) instead of rounding noise.
  CompensatedSum weighted;
  for (const ShiftedMoments& m : moments) {
    weighted.add(static_cast<double>(m.n) * (m.mean - moments.front().mean));
  }
  const double grandMean = moments.front().mean + weighted.value() / static_cast<double>(d.total);
  CompensatedSum between;
  for (const ShiftedMoments& m : moments) {
    const double diff = m.mean - grandMean;
    between.add(static_cast<double>(m.n) * diff * diff);
  }
  d.ssBetween = between.value();
  d.ssWithin = within.value();
  return d;
}

void checkFiniteSums(std::initializer_list<double> sums, const std::string& test) {
  for (const double x : sums) {
    if (!std::isfinite(x)) {
      throw DomainError(fmt::format("{}: the sums of squares overflow the range of double "
                                    "(values too large or too far apart, e.g. near +-1e308); "
                                    "rescale the data",
                                    test));
    }
  }
}

} // namespace depthcue::analysis::detail
