#pragma once

// Comparisons of every pair of groups after a one-way ANOVA, and the estimated marginal means
// they rest on, as R computes them (TukeyHSD, pairwise.t.test, p.adjust; Games-Howell as
// rstatix::games_howell_test). Each pair (i, j), i < j in group order, reports the difference
// mean_j - mean_i, as TukeyHSD's "j-i" rows.

#include "depthcue/analysis/group.hpp"

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace depthcue::analysis {

// Family-wise (Bonferroni, Holm) and false-discovery-rate (Benjamini-Hochberg) adjustment of
// a family of p-values, as R's p.adjust; None leaves them as they are.
enum class PAdjust { None, Bonferroni, Holm, BenjaminiHochberg };
std::optional<PAdjust> pAdjustNamed(std::string_view name); // "none", "bonferroni", "holm", "bh"
std::string_view pAdjustName(PAdjust method);
// Throws DomainError for a p outside [0, 1] or NaN.
std::vector<double> adjustP(std::span<const double> p, PAdjust method);

enum class PairwiseMethod {
  Tukey,       // Tukey HSD (Tukey-Kramer for unequal n): pooled SD, studentized range
  GamesHowell, // per-pair Welch SE and df, studentized range
  PooledT,     // Student's t with the pooled SD and df N - k, then adjusted
  WelchT       // Welch's t per pair, then adjusted
};
std::string_view pairwiseMethodName(PairwiseMethod method); // "tukey", "games-howell", ...
std::optional<PairwiseMethod> pairwiseMethodNamed(std::string_view name);

struct PairComparison {
  std::size_t first = 0, second = 0; // group indices, first < second
  double difference = 0.0;           // mean of second - mean of first
  double se = 0.0;                   // standard error of the difference
  double statistic = 0.0;            // q = |difference| / (se / sqrt 2) (Tukey, Games-Howell) or t
  double df = 0.0;
  double p = 1.0;                      // unadjusted two-sided (t methods); range p otherwise
  double pAdjusted = 1.0;              // what the method reports as its p
  std::optional<double> ciLow, ciHigh; // simultaneous (Tukey, Games-Howell) or per-pair
                                       // (t methods, unadjusted, as R gives none) intervals
};

struct PairwiseComparisons {
  PairwiseMethod method = PairwiseMethod::Tukey;
  PAdjust adjust = PAdjust::None; // the t methods; Tukey and Games-Howell adjust by the range
  double confidence = 0.95;
  std::optional<double> criticalQ; // Tukey: the studentized-range quantile of every interval
  std::vector<PairComparison> pairs;
};

// Throws DomainError for fewer than two groups, an empty group, a non-finite value, no
// residual degrees of freedom or zero pooled variance (Tukey, pooled t), a group of fewer than
// two values or a pair whose groups both have zero variance (Games-Howell, Welch t), or a
// confidence outside (0, 1).
PairwiseComparisons pairwiseComparisons(std::span<const Group> groups, PairwiseMethod method,
                                        PAdjust adjust = PAdjust::Holm, double confidence = 0.95);

// The estimated marginal mean of each group in a one-way model: its mean with the pooled
// standard error sqrt(MS_within / n) and a t interval on the ANOVA's residual df (as
// emmeans::emmeans(aov(...), "factor")).
struct MarginalMean {
  std::string name;
  std::size_t n = 0;
  double mean = 0.0, se = 0.0, df = 0.0, ciLow = 0.0, ciHigh = 0.0;
};
// Throws DomainError as oneWayAnova does, and for zero pooled variance.
std::vector<MarginalMean> marginalMeans(std::span<const Group> groups, double confidence = 0.95);

} // namespace depthcue::analysis
