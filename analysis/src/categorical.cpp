#include "depthcue/analysis/categorical.hpp"

#include "boost_call.hpp"
#include "depthcue/analysis/distributions.hpp"
#include "depthcue/core/error.hpp"
#include "shifted_sums.hpp"

#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <fmt/format.h>
#include <functional>
#include <limits>
#include <map>

namespace depthcue::analysis {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Margins {
  std::vector<double> rows, columns;
  double total = 0.0;
};

Margins checkedMargins(const CountTable& counts, std::string_view test) {
  if (counts.size() < 2 || counts.front().size() < 2) {
    throw DomainError(fmt::format("{}: the table needs at least two rows and two columns, got "
                                  "{} x {}",
                                  test, counts.size(), counts.empty() ? 0 : counts.front().size()));
  }
  Margins m;
  m.columns.assign(counts.front().size(), 0.0);
  for (std::size_t r = 0; r < counts.size(); ++r) {
    if (counts[r].size() != m.columns.size()) {
      throw DomainError(fmt::format("{}: row {} has {} counts where row 1 has {}", test, r + 1,
                                    counts[r].size(), m.columns.size()));
    }
    double row = 0.0;
    for (std::size_t c = 0; c < counts[r].size(); ++c) {
      const auto x = static_cast<double>(counts[r][c]);
      row += x;
      m.columns[c] += x;
    }
    m.rows.push_back(row);
    m.total += row;
  }
  for (std::size_t r = 0; r < m.rows.size(); ++r) {
    if (m.rows[r] == 0.0) {
      throw DomainError(
          fmt::format("{}: row {} has no counts, so its expected counts are 0", test, r + 1));
    }
  }
  for (std::size_t c = 0; c < m.columns.size(); ++c) {
    if (m.columns[c] == 0.0) {
      throw DomainError(
          fmt::format("{}: column {} has no counts, so its expected counts are 0", test, c + 1));
    }
  }
  return m;
}

double logFactorial(double n) {
  return std::lgamma(n + 1.0);
}

// The noncentral hypergeometric distribution of the (1, 1) cell of a 2 x 2 table given its
// margins, with odds ratio psi: P(X = x) proportional to choose(m, x) choose(n, k - x) psi^x,
// x in [lo, hi] (as R's fisher.test's dnhyper, pnhyper and mnhyper).
class NoncentralHypergeometric {
public:
  NoncentralHypergeometric(double m, double n, double k)
      : lo_(std::max(0.0, k - n)), hi_(std::min(k, m)) {
    for (double x = lo_; x <= hi_; x += 1.0) {
      logCentral_.push_back(logFactorial(m) - logFactorial(x) - logFactorial(m - x) +
                            logFactorial(n) - logFactorial(k - x) - logFactorial(n - k + x));
    }
  }
  double lo() const { return lo_; }
  double hi() const { return hi_; }

  std::vector<double> density(double psi) const {
    std::vector<double> d(logCentral_.size());
    const double logPsi = std::log(psi);
    double top = -kInf;
    for (std::size_t i = 0; i < d.size(); ++i) {
      d[i] = logCentral_[i] + logPsi * (lo_ + static_cast<double>(i));
      top = std::max(top, d[i]);
    }
    double sum = 0.0;
    for (double& x : d) {
      x = std::exp(x - top);
      sum += x;
    }
    for (double& x : d) {
      x /= sum;
    }
    return d;
  }
  double mean(double psi) const {
    if (psi == 0.0) {
      return lo_;
    }
    if (std::isinf(psi)) {
      return hi_;
    }
    const std::vector<double> d = density(psi);
    double mu = 0.0;
    for (std::size_t i = 0; i < d.size(); ++i) {
      mu += (lo_ + static_cast<double>(i)) * d[i];
    }
    return mu;
  }
  // P(X >= x) (upper) or P(X <= x).
  double tail(double x, double psi, bool upper) const {
    const std::vector<double> d = density(psi);
    detail::CompensatedSum sum;
    for (std::size_t i = 0; i < d.size(); ++i) {
      const double s = lo_ + static_cast<double>(i);
      if (upper ? s >= x : s <= x) {
        sum.add(d[i]);
      }
    }
    return sum.value();
  }

private:
  double lo_, hi_;
  std::vector<double> logCentral_;
};

// The root in psi of g(psi) = 0 for g monotone in psi, searched on (0, 1] when g(1) has the
// sign `belowOne` says and otherwise as 1 / t for t in (0, 1], as R does (to full precision
// where R's uniroot stops at 1e-4).
template <typename G>
double rootInOddsRatio(G&& g, bool belowOne) {
  auto solve = [](auto&& f) {
    const double low = std::numeric_limits<double>::epsilon(), high = 1.0;
    const double fLow = f(low), fHigh = f(high);
    if (fLow == 0.0) {
      return low;
    }
    if ((fLow > 0.0) == (fHigh > 0.0)) {
      return std::abs(fLow) < std::abs(fHigh) ? low : high;
    }
    std::uintmax_t iterations = 300;
    const auto r = boost::math::tools::toms748_solve(
        f, low, high, fLow, fHigh, boost::math::tools::eps_tolerance<double>(50), iterations);
    return 0.5 * (r.first + r.second);
  };
  if (belowOne) {
    return solve(g);
  }
  return 1.0 / solve([&](double t) { return g(1.0 / t); });
}

} // namespace

ChiSquareTest chiSquareIndependence(const CountTable& counts, bool yates) {
  const std::string test = "chi-squared test";
  const Margins m = checkedMargins(counts, test);
  ChiSquareTest out;
  out.df = static_cast<double>((m.rows.size() - 1) * (m.columns.size() - 1));
  out.smallestExpected = kInf;
  for (std::size_t r = 0; r < m.rows.size(); ++r) {
    out.expected.emplace_back();
    for (std::size_t c = 0; c < m.columns.size(); ++c) {
      const double e = m.rows[r] * m.columns[c] / m.total;
      out.expected[r].push_back(e);
      out.smallestExpected = std::min(out.smallestExpected, e);
    }
  }
  // R's chisq.test: the correction is min(0.5, |x - E|) over the cells, so it never
  // overshoots a table that already fits its expectation.
  double correction = 0.0;
  if (yates && out.df == 1.0) {
    correction = 0.5;
    for (std::size_t r = 0; r < 2; ++r) {
      for (std::size_t c = 0; c < 2; ++c) {
        correction =
            std::min(correction, std::abs(static_cast<double>(counts[r][c]) - out.expected[r][c]));
      }
    }
  }
  out.yates = correction > 0.0; // a table exactly at its expectation is not corrected (R)
  detail::CompensatedSum sum;
  for (std::size_t r = 0; r < m.rows.size(); ++r) {
    for (std::size_t c = 0; c < m.columns.size(); ++c) {
      const double e = out.expected[r][c];
      const double d = std::abs(static_cast<double>(counts[r][c]) - e) - correction;
      sum.add(d * d / e);
    }
  }
  out.statistic = sum.value();
  out.p = chiSquaredUpperP(out.statistic, out.df);
  return out;
}

FisherExactTest fisherExact(const CountTable& counts, double confidence) {
  const std::string test = "Fisher's exact test";
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw DomainError(fmt::format("{}: confidence must be in (0, 1), got {}", test, confidence));
  }
  const Margins m = checkedMargins(counts, test);
  FisherExactTest out;
  out.confidence = confidence;
  const double relErr = 1.0 + 1e-7;

  if (m.rows.size() == 2 && m.columns.size() == 2) {
    const double x = static_cast<double>(counts[0][0]);
    const NoncentralHypergeometric h(m.columns[0], m.columns[1], m.rows[0]);
    const std::vector<double> d = h.density(1.0);
    const double observed = d[static_cast<std::size_t>(x - h.lo())];
    detail::CompensatedSum p;
    for (const double v : d) {
      if (v <= observed * relErr) {
        p.add(v);
      }
    }
    out.p = std::min(1.0, p.value());
    out.steps = d.size();
    // The conditional MLE: the psi whose mean is x.
    if (x == h.lo()) {
      out.oddsRatio = 0.0;
    } else if (x == h.hi()) {
      out.oddsRatio = kInf;
    } else {
      const double mu = h.mean(1.0);
      out.oddsRatio =
          mu == x ? 1.0 : rootInOddsRatio([&](double psi) { return h.mean(psi) - x; }, mu > x);
    }
    const double alpha = (1.0 - confidence) / 2.0;
    // Upper end: P(X <= x; psi) = alpha; lower end: P(X >= x; psi) = alpha.
    if (x == h.hi()) {
      out.ciHigh = kInf;
    } else {
      const double at1 = h.tail(x, 1.0, false);
      out.ciHigh = at1 == alpha
                       ? 1.0
                       : rootInOddsRatio([&](double psi) { return h.tail(x, psi, false) - alpha; },
                                         at1 < alpha);
    }
    if (x == h.lo()) {
      out.ciLow = 0.0;
    } else {
      const double at1 = h.tail(x, 1.0, true);
      out.ciLow = at1 == alpha
                      ? 1.0
                      : rootInOddsRatio([&](double psi) { return h.tail(x, psi, true) - alpha; },
                                        at1 > alpha);
    }
    return out;
  }

  // r x c: the network algorithm (Mehta & Patel 1983), simply. A table's probability is
  // prod(row!) prod(col!) / N! times its weight exp(L), L = -sum log(cell!). The tables are
  // built column by column; a node is the sorted multiset of the rows' remaining totals
  // before a column (its completions do not depend on the path to it), and it keeps the
  // distinct L of the paths that reach it with their counts. At each node the completions'
  // L is bounded (each column alone, with the remaining totals as caps: spread evenly L is
  // largest, packed into the largest rows smallest); a path whose every completion is in the
  // p-value adds them in closed form (the weights of all completions of a node sum to
  // N'! / (prod r'! prod c'!)), one whose every completion is out is dropped, and only the
  // others go on to the next column.
  const std::size_t rows = m.rows.size(), cols = m.columns.size();
  // The p-value does not depend on the order of the columns, the work does: the largest
  // columns first split the paths early, while the bounds are tight (4x fewer steps on
  // fisher.test's job-satisfaction table than its own order).
  Margins sorted = m;
  std::sort(sorted.columns.begin(), sorted.columns.end(), std::greater<>());
  double logConstant = -logFactorial(m.total);
  for (const double r : m.rows) {
    logConstant += logFactorial(r);
  }
  for (const double c : m.columns) {
    logConstant += logFactorial(c);
  }
  double observedL = 0.0;
  for (const auto& row : counts) {
    for (const std::size_t x : row) {
      observedL -= logFactorial(static_cast<double>(x));
    }
  }
  // R's FEXACT counts a table as tied with the observed one within 3.45254e-7 in log
  // probability (its own tolerance, not the 2 x 2 rule's factor 1 + 1e-7).
  const double threshold = observedL + 3.45254e-7;
  std::size_t steps = 0;
  auto countSteps = [&](std::size_t n) {
    steps += n;
    if (steps > kFisherMaxSteps) {
      throw DomainError(fmt::format(
          "{}: the {} x {} table with N = {} needs more than {} steps to enumerate; use the "
          "chi-squared test",
          test, rows, cols, m.total, kFisherMaxSteps));
    }
  };
  // Every filling x of column c under `caps` (a node), as (the next node, -sum log x!).
  auto forEachFilling = [&](const std::vector<double>& caps, double total, auto&& visit) {
    std::vector<double> x(rows, 0.0), after(rows);
    auto fillRow = [&](auto&& self, std::size_t r, double columnLeft, double dl) -> void {
      if (r + 1 == rows) {
        if (columnLeft > caps[r]) {
          return;
        }
        x[r] = columnLeft;
        for (std::size_t i = 0; i < rows; ++i) {
          after[i] = caps[i] - x[i];
        }
        std::sort(after.begin(), after.end());
        visit(after, dl - logFactorial(columnLeft));
        return;
      }
      double roomBelow = 0.0;
      for (std::size_t i = r + 1; i < rows; ++i) {
        roomBelow += caps[i];
      }
      const double low = std::max(0.0, columnLeft - roomBelow);
      const double high = std::min(caps[r], columnLeft);
      for (double v = low; v <= high; v += 1.0) {
        x[r] = v;
        self(self, r + 1, columnLeft - v, dl - logFactorial(v));
      }
    };
    fillRow(fillRow, 0, total, 0.0);
  };
  // The exact largest and smallest L of a node's completions (the longest and shortest paths
  // of the network), memoized per node.
  std::vector<std::map<std::vector<double>, std::pair<double, double>>> boundsMemo(cols);
  auto completionBounds = [&](auto&& self, std::size_t c,
                              const std::vector<double>& caps) -> std::pair<double, double> {
    if (c + 1 == cols) {
      double l = 0.0;
      for (const double r : caps) {
        l -= logFactorial(r);
      }
      return {l, l};
    }
    if (const auto found = boundsMemo[c].find(caps); found != boundsMemo[c].end()) {
      return found->second;
    }
    std::pair<double, double> bounds{-kInf, kInf};
    forEachFilling(caps, sorted.columns[c], [&](const std::vector<double>& after, double dl) {
      countSteps(1);
      const auto [most, least] = self(self, c + 1, std::vector<double>(after));
      bounds.first = std::max(bounds.first, dl + most);
      bounds.second = std::min(bounds.second, dl + least);
    });
    boundsMemo[c][caps] = bounds;
    return bounds;
  };
  // Paths into a node: L rounded to 1e-9 (equal sums of log-factorials met in another order)
  // -> {L, count}.
  using Paths = std::map<long long, std::pair<double, double>>;
  auto keyOf = [](double l) { return std::llround(l * 1e9); };
  std::map<std::vector<double>, Paths> nodes;
  {
    std::vector<double> start(m.rows);
    std::sort(start.begin(), start.end());
    nodes[start][keyOf(0.0)] = {0.0, 1.0};
  }
  detail::CompensatedSum p;
  for (std::size_t c = 0; c < cols; ++c) {
    std::map<std::vector<double>, Paths> next;
    for (const auto& [caps, paths] : nodes) {
      const auto [most, least] = completionBounds(completionBounds, c, caps);
      double left = 0.0, logTotal = 0.0;
      for (std::size_t j = c; j < cols; ++j) {
        left += sorted.columns[j];
        logTotal -= logFactorial(sorted.columns[j]);
      }
      logTotal += logFactorial(left);
      for (const double r : caps) {
        logTotal -= logFactorial(r);
      }
      std::vector<std::pair<double, double>> open;
      for (const auto& [key, path] : paths) {
        const auto [l, count] = path;
        if (l + least > threshold) {
          continue; // every completion is more probable than the observed table
        }
        if (l + most <= threshold) {
          p.add(count * std::exp(logConstant + l + logTotal));
          continue;
        }
        open.push_back(path);
      }
      if (open.empty()) {
        continue;
      }
      if (c + 1 == cols) {
        continue; // a whole table: the bounds (most = least) have decided it
      }
      forEachFilling(caps, sorted.columns[c], [&](const std::vector<double>& after, double dl) {
        countSteps(open.size());
        Paths& into = next[after];
        for (const auto& [l, count] : open) {
          auto& slot = into[keyOf(l + dl)];
          slot.first = l + dl;
          slot.second += count;
        }
      });
    }
    nodes = std::move(next);
  }
  out.p = std::min(1.0, p.value());
  out.steps = steps;
  return out;
}

TwoProportionTest twoProportionTest(std::size_t k1, std::size_t n1, std::size_t k2, std::size_t n2,
                                    bool yates, double confidence) {
  const std::string test = "two-proportion test";
  if (n1 == 0 || n2 == 0) {
    throw DomainError(fmt::format("{}: each group needs at least one trial", test));
  }
  if (k1 > n1 || k2 > n2) {
    throw DomainError(
        fmt::format("{}: successes exceed trials ({} of {}, {} of {})", test, k1, n1, k2, n2));
  }
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw DomainError(fmt::format("{}: confidence must be in (0, 1), got {}", test, confidence));
  }
  const double x[2] = {static_cast<double>(k1), static_cast<double>(k2)};
  const double n[2] = {static_cast<double>(n1), static_cast<double>(n2)};
  const double pooled = (x[0] + x[1]) / (n[0] + n[1]);
  if (pooled == 0.0 || pooled == 1.0) {
    throw DomainError(fmt::format("{}: every trial has the same outcome ({} of {}), so the "
                                  "proportions cannot differ in the data",
                                  test, k1 + k2, n1 + n2));
  }
  TwoProportionTest out;
  out.yates = yates;
  out.confidence = confidence;
  out.p1 = x[0] / n[0];
  out.p2 = x[1] / n[1];
  const double delta = out.p1 - out.p2;
  const double inverseSum = 1.0 / n[0] + 1.0 / n[1];
  // R's prop.test: the correction is at most |p1 - p2| / (1/n1 + 1/n2) (= |x_i - n_i p|),
  // in the statistic and in the interval alike.
  const double correction = yates ? std::min(0.5, std::abs(delta) / inverseSum) : 0.0;
  detail::CompensatedSum sum;
  for (int i = 0; i < 2; ++i) {
    const double e[2] = {n[i] * pooled, n[i] * (1.0 - pooled)};
    const double o[2] = {x[i], n[i] - x[i]};
    for (int j = 0; j < 2; ++j) {
      const double d = std::abs(o[j] - e[j]) - correction;
      sum.add(d * d / e[j]);
    }
  }
  out.statistic = sum.value();
  out.p = chiSquaredUpperP(out.statistic, 1.0);
  const double z =
      boost::math::quantile(boost::math::normal_distribution<double>(), 0.5 + confidence / 2.0);
  const double width =
      z * std::sqrt(out.p1 * (1.0 - out.p1) / n[0] + out.p2 * (1.0 - out.p2) / n[1]) +
      correction * inverseSum;
  out.ciLow = std::max(delta - width, -1.0);
  out.ciHigh = std::min(delta + width, 1.0);
  return out;
}

} // namespace depthcue::analysis
