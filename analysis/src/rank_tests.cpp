#include "depthcue/analysis/rank_tests.hpp"

#include "boost_call.hpp"
#include "depthcue/analysis/distributions.hpp"
#include "depthcue/core/error.hpp"

#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <fmt/format.h>
#include <numeric>

namespace depthcue::analysis {

namespace {

constexpr std::size_t kExactBelow = 50; // R's rule: exact p below 50 values per group

void checkFinite(std::span<const double> values, const char* test) {
  for (const double v : values) {
    if (!std::isfinite(v)) {
      throw DomainError(fmt::format("{}: a value is not finite ({})", test, v));
    }
  }
}

// Σ (t³ − t) over the tie groups of `values`.
double tieSum(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  double sum = 0.0;
  for (std::size_t i = 0; i < values.size();) {
    std::size_t j = i;
    while (j < values.size() && values[j] == values[i]) {
      ++j;
    }
    const auto t = static_cast<double>(j - i);
    sum += t * t * t - t;
    i = j;
  }
  return sum;
}

// Two-sided normal p with R's continuity correction: z = (x − mean − sign·0.5) / sd.
double normalP(double x, double mean, double sd) {
  double z = x - mean;
  z = (z - (z > 0 ? 0.5 : z < 0 ? -0.5 : 0.0)) / sd;
  return detail::boostCall(fmt::format("normal tail at z = {}", z), [&] {
    const boost::math::normal_distribution<double> n;
    return std::min(1.0, 2.0 * std::min(boost::math::cdf(n, z),
                                        boost::math::cdf(boost::math::complement(n, z))));
  });
}

bool allTied(const std::vector<double>& values) {
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  return *lo == *hi;
}

// Counts of each rank sum of m ranks chosen from 1..n (rank-sum null), as doubles.
std::vector<double> rankSumCounts(std::size_t m, std::size_t n) {
  // ways[j][s]: subsets of size j with sum s, built one rank at a time.
  const std::size_t maxSum = m * (2 * n - m + 1) / 2;
  std::vector<std::vector<double>> ways(m + 1, std::vector<double>(maxSum + 1, 0.0));
  ways[0][0] = 1.0;
  for (std::size_t r = 1; r <= n; ++r) {
    for (std::size_t j = std::min(m, r); j >= 1; --j) {
      for (std::size_t s = maxSum; s >= r; --s) {
        ways[j][s] += ways[j - 1][s - r];
      }
    }
  }
  return ways[m];
}

// Two-sided exact p of a statistic x with null counts `counts` (index = statistic value
// shifted by `offset`), centre `centre`, as R: double the smaller tail, at most 1.
double exactP(const std::vector<double>& counts, double x, double offset, double centre) {
  const double total = std::accumulate(counts.begin(), counts.end(), 0.0);
  double tail = 0.0;
  const auto xi = static_cast<long>(std::llround(x + offset));
  if (x > centre) {
    for (std::size_t s = static_cast<std::size_t>(xi); s < counts.size(); ++s) {
      tail += counts[s];
    }
  } else {
    for (long s = 0; s <= xi && s < static_cast<long>(counts.size()); ++s) {
      tail += counts[static_cast<std::size_t>(s)];
    }
  }
  return std::min(1.0, 2.0 * tail / total);
}

} // namespace

std::vector<double> midranks(std::span<const double> values) {
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t i, std::size_t j) { return values[i] < values[j]; });
  std::vector<double> ranks(values.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j < order.size() && values[order[j]] == values[order[i]]) {
      ++j;
    }
    const double rank = 0.5 * static_cast<double>(i + 1 + j); // mean of ranks i+1 .. j
    for (std::size_t k = i; k < j; ++k) {
      ranks[order[k]] = rank;
    }
    i = j;
  }
  return ranks;
}

RankTest wilcoxonRankSum(std::span<const double> a, std::span<const double> b) {
  const char* test = "Wilcoxon rank-sum test";
  if (a.empty() || b.empty()) {
    throw DomainError(fmt::format("{}: each group needs at least one value", test));
  }
  checkFinite(a, test);
  checkFinite(b, test);
  std::vector<double> all(a.begin(), a.end());
  all.insert(all.end(), b.begin(), b.end());
  const std::vector<double> ranks = midranks(all);
  const auto n1 = static_cast<double>(a.size());
  const auto n2 = static_cast<double>(b.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sum += ranks[i];
  }
  RankTest r;
  r.n = all.size();
  r.statistic = sum - n1 * (n1 + 1.0) / 2.0;
  const double ties = tieSum(all);
  r.ties = ties > 0.0;
  r.exact = a.size() < kExactBelow && b.size() < kExactBelow && !r.ties;
  if (r.exact) {
    // W = rank sum − n1(n1 + 1)/2, so the rank-sum counts sit n1(n1 + 1)/2 above W.
    r.p = exactP(rankSumCounts(a.size(), all.size()), r.statistic, n1 * (n1 + 1.0) / 2.0,
                 n1 * n2 / 2.0);
  } else {
    const double n = n1 + n2;
    const double sd = std::sqrt(n1 * n2 / 12.0 * ((n + 1.0) - ties / (n * (n - 1.0))));
    if (allTied(all) || !(sd > 0.0)) {
      throw DomainError(fmt::format("{}: every value is tied, so the test is undefined", test));
    }
    r.p = normalP(r.statistic, n1 * n2 / 2.0, sd);
  }
  return r;
}

RankTest wilcoxonSignedRank(std::span<const double> a, std::span<const double> b) {
  const char* test = "Wilcoxon signed-rank test";
  if (a.size() != b.size()) {
    throw DomainError(
        fmt::format("{}: {} values against {}; each needs its pair", test, a.size(), b.size()));
  }
  checkFinite(a, test);
  checkFinite(b, test);
  std::vector<double> differences;
  bool zeros = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double d = a[i] - b[i];
    if (d == 0.0) {
      zeros = true;
    } else {
      differences.push_back(d);
    }
  }
  if (differences.empty()) {
    throw DomainError(fmt::format("{}: every difference is zero, so the test is undefined", test));
  }
  std::vector<double> magnitudes;
  for (const double d : differences) {
    magnitudes.push_back(std::abs(d));
  }
  const std::vector<double> ranks = midranks(magnitudes);
  RankTest r;
  r.n = differences.size();
  for (std::size_t i = 0; i < differences.size(); ++i) {
    r.statistic += differences[i] > 0.0 ? ranks[i] : 0.0;
  }
  const double ties = tieSum(magnitudes);
  r.ties = ties > 0.0 || zeros;
  const auto n = static_cast<double>(r.n);
  r.exact = r.n < kExactBelow && !r.ties;
  if (r.exact) {
    // The null of V: every subset of the ranks 1..n equally likely.
    const std::size_t maxSum = r.n * (r.n + 1) / 2;
    std::vector<double> counts(maxSum + 1, 0.0);
    counts[0] = 1.0;
    for (std::size_t k = 1; k <= r.n; ++k) {
      for (std::size_t s = maxSum; s >= k; --s) {
        counts[s] += counts[s - k];
      }
    }
    r.p = exactP(counts, r.statistic, 0.0, n * (n + 1.0) / 4.0);
  } else {
    const double sd = std::sqrt(n * (n + 1.0) * (2.0 * n + 1.0) / 24.0 - ties / 48.0);
    r.p = normalP(r.statistic, n * (n + 1.0) / 4.0, sd);
  }
  return r;
}

RankTest kruskalWallis(const std::vector<std::vector<double>>& groups) {
  const char* test = "Kruskal-Wallis test";
  if (groups.size() < 2) {
    throw DomainError(fmt::format("{}: needs at least two groups, got {}", test, groups.size()));
  }
  std::vector<double> all;
  for (const auto& g : groups) {
    if (g.empty()) {
      throw DomainError(fmt::format("{}: a group has no values", test));
    }
    checkFinite(g, test);
    all.insert(all.end(), g.begin(), g.end());
  }
  const std::vector<double> ranks = midranks(all);
  const auto n = static_cast<double>(all.size());
  double sum = 0.0;
  std::size_t at = 0;
  for (const auto& g : groups) {
    double rankSum = 0.0;
    for (std::size_t i = 0; i < g.size(); ++i) {
      rankSum += ranks[at++];
    }
    sum += rankSum * rankSum / static_cast<double>(g.size());
  }
  const double ties = tieSum(all);
  const double correction = 1.0 - ties / (n * n * n - n);
  // All tied, judged on the values: at large n, n³ − n and the tie sum round differently.
  if (allTied(all) || !(correction > 0.0)) {
    throw DomainError(fmt::format("{}: every value is tied, so the test is undefined", test));
  }
  RankTest r;
  r.n = all.size();
  r.ties = ties > 0.0;
  // Equal rank means give H = 0 exactly in theory and -1e-14 in rounding; the chi-squared
  // tail needs x >= 0 (R: p = 1).
  r.statistic = std::max(0.0, (12.0 / (n * (n + 1.0)) * sum - 3.0 * (n + 1.0)) / correction);
  r.df = static_cast<double>(groups.size() - 1);
  r.p = chiSquaredUpperP(r.statistic, r.df);
  return r;
}

RankTest friedman(const std::vector<std::vector<double>>& blocks) {
  const char* test = "Friedman test";
  if (blocks.empty()) {
    throw DomainError(fmt::format("{}: no blocks", test));
  }
  const std::size_t k = blocks.front().size();
  if (k < 2) {
    throw DomainError(fmt::format("{}: needs at least two treatments, got {}", test, k));
  }
  std::vector<double> columnSums(k, 0.0);
  double ties = 0.0;
  for (const auto& block : blocks) {
    if (block.size() != k) {
      throw DomainError(
          fmt::format("{}: a block has {} values where the first has {}", test, block.size(), k));
    }
    checkFinite(block, test);
    const std::vector<double> ranks = midranks(block);
    for (std::size_t j = 0; j < k; ++j) {
      columnSums[j] += ranks[j];
    }
    ties += tieSum(block);
  }
  const auto n = static_cast<double>(blocks.size());
  const auto kk = static_cast<double>(k);
  double squares = 0.0;
  for (const double s : columnSums) {
    squares += (s - n * (kk + 1.0) / 2.0) * (s - n * (kk + 1.0) / 2.0);
  }
  const double denominator = n * kk * (kk + 1.0) - ties / (kk - 1.0);
  if (denominator == 0.0) {
    throw DomainError(
        fmt::format("{}: every block is tied throughout, so the test is undefined", test));
  }
  RankTest r;
  r.n = blocks.size();
  r.ties = ties > 0.0;
  r.statistic = std::max(0.0, 12.0 * squares / denominator);
  r.df = kk - 1.0;
  r.p = chiSquaredUpperP(r.statistic, r.df);
  return r;
}

} // namespace depthcue::analysis
