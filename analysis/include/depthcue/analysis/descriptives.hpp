#pragma once

#include "depthcue/analysis/group.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace depthcue::analysis {

// Per-group summary. Quantities that need a spread estimate are undefined for a single value
// and are then empty rather than NaN.
struct GroupDescriptives {
  std::string name;
  std::size_t n = 0;
  double mean = 0.0;
  std::optional<double> sd;     // sample SD (n - 1 denominator); empty when n == 1
  std::optional<double> sem;    // sd / sqrt(n); empty when n == 1
  std::optional<double> ciLow;  // confidence interval of the mean from Student's t (df = n - 1)
  std::optional<double> ciHigh; //   ... empty when n == 1
  double confidence = 0.95;
};

// The sample median (the mean of the two middle values for an even count); empty for no values.
std::optional<double> median(std::vector<double> values);

// Throws DomainError for an empty group, a non-finite value or a confidence outside (0, 1).
GroupDescriptives describe(const Group& group, double confidence = 0.95);

} // namespace depthcue::analysis
