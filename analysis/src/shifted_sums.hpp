#pragma once

// Internal: accurate sums and two-pass group moments shared by the ANOVA family.

#include "depthcue/analysis/group.hpp"

#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

namespace depthcue::analysis::detail {

// Neumaier's compensated sum: the error of each addition is carried separately, so long
// sums of mixed magnitudes stay accurate to a few ulps.
class CompensatedSum {
public:
  void add(double x) {
    const double t = sum_ + x;
    if (std::abs(sum_) >= std::abs(x)) {
      carry_ += (sum_ - t) + x;
    } else {
      carry_ += (x - t) + sum_;
    }
    sum_ = t;
  }
  double value() const { return sum_ + carry_; }

private:
  double sum_ = 0.0;
  double carry_ = 0.0;
};

// Moments of one group in coordinates shifted by a common reference value: subtracting a
// nearby reference is exact (Sterbenz), so a huge shared offset never reaches the squares.
struct ShiftedMoments {
  std::size_t n = 0;
  double mean = 0.0; // mean of (x - shift), refined by a second pass
  double ss = 0.0;   // sum of (x - shift - mean)^2
};

ShiftedMoments shiftedMoments(std::span<const double> values, double shift);

// "group 'name'", or "group N" (1-based) for an unnamed group, for messages.
std::string groupLabel(const Group& group, std::size_t index);

// Throws DomainError "<test>: ..." for fewer than two groups, an empty group or a non-finite
// value.
void checkGroups(std::span<const Group> groups, const std::string& test);

// Result of the classic one-way decomposition before any degenerate case is judged.
struct Decomposition {
  std::size_t k = 0, total = 0;
  double ssBetween = 0.0, ssWithin = 0.0;
};
Decomposition decompose(std::span<const Group> groups);

// Throws DomainError "TEST: the sums of squares overflow (...)" unless every quantity is finite:
// values near +-1e308 are finite but their squared deviations are not.
void checkFiniteSums(std::initializer_list<double> sums, const std::string& test);

} // namespace depthcue::analysis::detail
