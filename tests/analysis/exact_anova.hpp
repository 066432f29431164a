#pragma once

// Test helper: the one-way ANOVA sums of squares in exact integer arithmetic, for values that
// are exact binary fractions u / scale (u an integer). Independent of the library: it uses the
// textbook raw-sum formulas, which are exact here because nothing is rounded before the final
// division.

#include <cstdint>
#include <numeric>
#include <vector>

namespace depthcue::test {

struct ExactAnova {
  long double ssBetween = 0.0L;
  long double ssWithin = 0.0L;
};

// groups[g] holds the integers u of group g; every value is u / scale.
inline ExactAnova exactAnova(const std::vector<std::vector<std::int64_t>>& groups,
                             std::int64_t scale) {
  __extension__ typedef __int128 Int; // GCC/Clang extension; exact to 1.7e38
  Int total = 0;
  Int count = 0;
  Int denominator = 1; // lcm of every n_g and N
  std::vector<Int> sums;
  long double ssWithinScaled = 0.0L;
  for (const auto& g : groups) {
    Int s = 0;
    Int q = 0;
    for (std::int64_t u : g) {
      s += u;
      q += static_cast<Int>(u) * u;
    }
    const Int n = static_cast<Int>(g.size());
    // n * SS_g * scale^2 = n * sum(u^2) - (sum u)^2, exactly.
    const Int numerator = n * q - s * s;
    ssWithinScaled += static_cast<long double>(numerator) / static_cast<long double>(n);
    sums.push_back(s);
    total += s;
    count += n;
    denominator = std::lcm(static_cast<std::int64_t>(denominator), static_cast<std::int64_t>(n));
  }
  denominator = std::lcm(static_cast<std::int64_t>(denominator), static_cast<std::int64_t>(count));
  // SS_between * scale^2 = sum S_g^2 / n_g - S^2 / N, over a common denominator.
  Int between = 0;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    between += sums[g] * sums[g] * (denominator / static_cast<Int>(groups[g].size()));
  }
  between -= total * total * (denominator / count);
  const long double scale2 = static_cast<long double>(scale) * static_cast<long double>(scale);
  ExactAnova r;
  r.ssBetween = static_cast<long double>(between) / static_cast<long double>(denominator) / scale2;
  r.ssWithin = ssWithinScaled / scale2;
  return r;
}

} // namespace depthcue::test
