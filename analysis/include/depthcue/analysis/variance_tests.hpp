#pragma once

#include "depthcue/analysis/group.hpp"

#include <span>

namespace depthcue::analysis {

// A test of equal variances: a one-way ANOVA on absolute deviations from a group centre.
struct VarianceTest {
  double f = 0.0, df1 = 0.0, df2 = 0.0, p = 1.0; // f = +inf, p = 0 when deviations are
                                                 // constant within every group but not across
};

// Both throw DomainError for fewer than two groups, an empty group, no group with more than
// two values (its deviations are then equal by construction) and all deviations equal (0/0).

// Levene's test, deviations from the group means (car::leveneTest(center = mean)).
VarianceTest leveneTest(std::span<const Group> groups);
// Brown-Forsythe test, deviations from the group medians (car::leveneTest default).
VarianceTest brownForsytheTest(std::span<const Group> groups);

} // namespace depthcue::analysis
