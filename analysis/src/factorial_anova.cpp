#include "depthcue/analysis/factorial_anova.hpp"

#include "depthcue/analysis/distributions.hpp"
#include "depthcue/core/error.hpp"
#include "sphericity.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fmt/ranges.h>

namespace depthcue::analysis {

namespace {

constexpr const char* kTest = "factorial ANOVA";

using Term = std::vector<std::size_t>;
using Matrix = std::vector<std::vector<double>>;
using Column = std::vector<double>;

bool contains(const Term& outer, const Term& inner) {
  return std::includes(outer.begin(), outer.end(), inner.begin(), inner.end());
}

// Householder QR of the columns x (each of n rows), applied to the columns y: the first
// x.size() entries of each Q'y (the effects) and the residual sums of cross-products of the
// rest. A column that is (up to 1e-10 of its length) a combination of those before it makes
// the fit rank-deficient: `deficient` then holds its index.
struct LeastSquares {
  Matrix effects; // effects[column of y][column of x]
  Matrix residualSsp;
  std::optional<std::size_t> deficient;
};

LeastSquares leastSquares(Matrix x, Matrix y) {
  const std::size_t q = x.size();
  const std::size_t n = y.empty() ? 0 : y.front().size();
  LeastSquares out;
  std::vector<double> originalNorm(q, 0.0);
  for (std::size_t j = 0; j < q; ++j) {
    for (const double v : x[j]) {
      originalNorm[j] += v * v;
    }
    originalNorm[j] = std::sqrt(originalNorm[j]);
  }
  Column v(n);
  const auto reflect = [&](std::size_t j, double vNorm2, Column& col) {
    double s = 0.0;
    for (std::size_t i = j; i < n; ++i) {
      s += v[i] * col[i];
    }
    const double scale = 2.0 * s / vNorm2;
    for (std::size_t i = j; i < n; ++i) {
      col[i] -= scale * v[i];
    }
  };
  for (std::size_t j = 0; j < q; ++j) {
    double norm2 = 0.0;
    for (std::size_t i = j; i < n; ++i) {
      norm2 += x[j][i] * x[j][i];
    }
    const double norm = std::sqrt(norm2);
    if (j >= n || !(norm > 1e-10 * originalNorm[j])) {
      out.deficient = j;
      return out;
    }
    const double alpha = x[j][j] > 0.0 ? -norm : norm;
    double vNorm2 = 0.0;
    for (std::size_t i = j; i < n; ++i) {
      v[i] = x[j][i] - (i == j ? alpha : 0.0);
      vNorm2 += v[i] * v[i];
    }
    for (std::size_t k = j + 1; k < q; ++k) {
      reflect(j, vNorm2, x[k]);
    }
    for (Column& col : y) {
      reflect(j, vNorm2, col);
    }
  }
  const std::size_t d = y.size();
  out.effects.assign(d, Column(q, 0.0));
  out.residualSsp.assign(d, Column(d, 0.0));
  for (std::size_t a = 0; a < d; ++a) {
    std::copy(y[a].begin(), y[a].begin() + static_cast<std::ptrdiff_t>(q), out.effects[a].begin());
    for (std::size_t b = 0; b <= a; ++b) {
      double s = 0.0;
      for (std::size_t i = q; i < n; ++i) {
        s += y[a][i] * y[b][i];
      }
      out.residualSsp[a][b] = out.residualSsp[b][a] = s;
    }
  }
  return out;
}

// The orthonormal contrasts of within term T as columns of an m × d_T matrix (cells row-major,
// the first factor slowest): the Kronecker product over the within factors of Helmert
// contrasts (factors in T) or the normalised ones vector (the others).
Matrix withinContrasts(const std::vector<std::size_t>& levels, const Term& term) {
  Matrix m{{1.0}}; // rows: cells so far; columns: contrasts so far
  for (std::size_t f = 0; f < levels.size(); ++f) {
    const std::size_t l = levels[f];
    Matrix a; // l × k
    if (std::binary_search(term.begin(), term.end(), f)) {
      const Matrix helmert = detail::orthonormalHelmert(l);
      a.assign(l, Column(l - 1, 0.0));
      for (std::size_t c = 0; c + 1 < l; ++c) {
        for (std::size_t r = 0; r < l; ++r) {
          a[r][c] = helmert[c][r];
        }
      }
    } else {
      a.assign(l, Column(1, 1.0 / std::sqrt(static_cast<double>(l))));
    }
    const std::size_t k = a.front().size();
    Matrix next(m.size() * l, Column(m.front().size() * k, 0.0));
    for (std::size_t i = 0; i < m.size(); ++i) {
      for (std::size_t j = 0; j < m.front().size(); ++j) {
        for (std::size_t r = 0; r < l; ++r) {
          for (std::size_t c = 0; c < k; ++c) {
            next[i * l + r][j * k + c] = m[i][j] * a[r][c];
          }
        }
      }
    }
    m = std::move(next);
  }
  return m;
}

// The sum-to-zero (R's contr.sum) columns of between term `term`: the products of one coding
// column per factor, every combination. Level L − 1 of a factor codes −1 in each of its
// columns.
Matrix termColumns(const FactorialDesign& design, const FactorialData& data, const Term& term) {
  const std::size_t n = data.values.size();
  Matrix cols{Column(n, 1.0)};
  for (const std::size_t f : term) {
    const std::size_t codes = design.betweenLevels[f] - 1;
    Matrix next;
    for (const Column& base : cols) {
      for (std::size_t c = 0; c < codes; ++c) {
        Column col(n);
        for (std::size_t u = 0; u < n; ++u) {
          const std::size_t level = data.between[u][f];
          const double code = level == c ? 1.0 : level == codes ? -1.0 : 0.0;
          col[u] = base[u] * code;
        }
        next.push_back(std::move(col));
      }
    }
    cols = std::move(next);
  }
  return cols;
}

void validate(const FactorialDesign& design, const FactorialData& data, std::size_t cells) {
  if (design.betweenNames.size() != design.betweenLevels.size() ||
      design.withinNames.size() != design.withinLevels.size()) {
    throw DomainError(fmt::format("{}: each factor needs a name and a level count", kTest));
  }
  if (design.betweenLevels.empty() && design.withinLevels.empty()) {
    throw DomainError(fmt::format("{}: needs at least one factor", kTest));
  }
  const auto checkLevels = [](const std::vector<std::string>& names,
                              const std::vector<std::size_t>& levels) {
    for (std::size_t f = 0; f < levels.size(); ++f) {
      if (levels[f] < 2) {
        throw DomainError(fmt::format("{}: factor '{}' has {} level{}; a factor needs at least two",
                                      kTest, names[f], levels[f], levels[f] == 1 ? "" : "s"));
      }
    }
  };
  checkLevels(design.betweenNames, design.betweenLevels);
  checkLevels(design.withinNames, design.withinLevels);
  if (data.between.size() != data.values.size()) {
    throw DomainError(fmt::format("{}: {} units have between-factor levels but {} have values",
                                  kTest, data.between.size(), data.values.size()));
  }
  for (std::size_t u = 0; u < data.values.size(); ++u) {
    if (data.values[u].size() != cells) {
      throw DomainError(fmt::format("{}: unit {} has {} values where the design has {} cells",
                                    kTest, u + 1, data.values[u].size(), cells));
    }
    for (const double v : data.values[u]) {
      if (!std::isfinite(v)) {
        throw DomainError(
            fmt::format("{}: unit {} has a value that is not finite ({})", kTest, u + 1, v));
      }
    }
    if (data.between[u].size() != design.betweenLevels.size()) {
      throw DomainError(fmt::format("{}: unit {} has {} between-factor levels for {} factors",
                                    kTest, u + 1, data.between[u].size(),
                                    design.betweenLevels.size()));
    }
    for (std::size_t f = 0; f < design.betweenLevels.size(); ++f) {
      if (data.between[u][f] >= design.betweenLevels[f]) {
        throw DomainError(fmt::format("{}: unit {} has level {} of '{}', which has {}", kTest,
                                      u + 1, data.between[u][f] + 1, design.betweenNames[f],
                                      design.betweenLevels[f]));
      }
    }
  }
}

// The first between cell without a unit, as "a = 2, b = 1" (1-based levels).
std::string firstEmptyCell(const FactorialDesign& design, const FactorialData& data) {
  const std::vector<std::size_t>& levels = design.betweenLevels;
  std::size_t cells = 1;
  for (const std::size_t l : levels) {
    cells *= l;
  }
  std::vector<bool> seen(cells, false);
  for (const auto& unit : data.between) {
    std::size_t index = 0;
    for (std::size_t f = 0; f < levels.size(); ++f) {
      index = index * levels[f] + unit[f];
    }
    seen[index] = true;
  }
  for (std::size_t index = 0; index < cells; ++index) {
    if (!seen[index]) {
      std::vector<std::string> parts(levels.size());
      std::size_t rest = index;
      for (std::size_t f = levels.size(); f-- > 0;) {
        parts[f] = fmt::format("{} = level {}", design.betweenNames[f], rest % levels[f] + 1);
        rest /= levels[f];
      }
      return fmt::format("{}", fmt::join(parts, ", "));
    }
  }
  return "";
}

std::string withinTermName(const FactorialDesign& design, const Term& term) {
  if (term.empty()) {
    return "between units";
  }
  std::vector<std::string> names;
  for (const std::size_t f : term) {
    names.push_back(design.withinNames[f]);
  }
  return fmt::format("{}", fmt::join(names, ":"));
}

} // namespace

std::vector<std::vector<std::size_t>> factorialTerms(std::size_t count) {
  std::vector<std::vector<std::size_t>> terms{{}};
  for (std::size_t size = 1; size <= count; ++size) {
    std::vector<bool> chosen(count, false);
    std::fill(chosen.begin(), chosen.begin() + static_cast<std::ptrdiff_t>(size), true);
    do {
      std::vector<std::size_t> t;
      for (std::size_t i = 0; i < count; ++i) {
        if (chosen[i]) {
          t.push_back(i);
        }
      }
      terms.push_back(t);
    } while (std::prev_permutation(chosen.begin(), chosen.end()));
  }
  return terms;
}

std::string effectName(const FactorialEffect& effect, const FactorialDesign& design) {
  std::vector<std::string> names;
  for (const std::size_t f : effect.between) {
    names.push_back(design.betweenNames[f]);
  }
  for (const std::size_t f : effect.within) {
    names.push_back(design.withinNames[f]);
  }
  return names.empty() ? "(Intercept)" : fmt::format("{}", fmt::join(names, ":"));
}

FactorialAnova factorialAnova(const FactorialDesign& design, const FactorialData& data,
                              SumOfSquaresType type) {
  std::size_t cells = 1;
  for (const std::size_t l : design.withinLevels) {
    cells *= l;
  }
  validate(design, data, cells);
  const std::size_t n = data.values.size();

  // The between model: one block of columns per term, the intercept first.
  const std::vector<Term> betweenTerms = factorialTerms(design.betweenLevels.size());
  std::vector<Matrix> blocks;
  std::size_t parameters = 0;
  for (const Term& t : betweenTerms) {
    blocks.push_back(termColumns(design, data, t));
    parameters += blocks.back().size();
  }
  if (n <= parameters) {
    throw DomainError(fmt::format("{}: {} units leave no residual degrees of freedom for {} "
                                  "between-model parameters",
                                  kTest, n, parameters));
  }

  // Every within term's contrast scores, side by side: columns [offset[T], offset[T] + d_T).
  const std::vector<Term> withinTerms = factorialTerms(design.withinLevels.size());
  const double shift = data.values.front().front();
  // Scores in units of the largest deviation, so data spanning 1e155 cannot overflow the
  // squares: F, p and the effect sizes are ratios and do not see the scale; the reported
  // sums of squares are scaled back (and may then be infinite, honestly).
  double scale = 0.0;
  for (const auto& unit : data.values) {
    for (const double v : unit) {
      scale = std::max(scale, std::abs(v - shift));
    }
  }
  if (!(scale > 0.0) || !std::isfinite(scale)) {
    scale = 1.0;
  }
  Matrix scores;
  std::vector<std::size_t> offset, width;
  for (const Term& t : withinTerms) {
    const Matrix p = withinContrasts(design.withinLevels, t);
    offset.push_back(scores.size());
    width.push_back(p.front().size());
    for (std::size_t a = 0; a < p.front().size(); ++a) {
      Column col(n, 0.0);
      for (std::size_t u = 0; u < n; ++u) {
        for (std::size_t c = 0; c < cells; ++c) {
          col[u] += (data.values[u][c] - shift) / scale * p[c][a];
        }
      }
      scores.push_back(std::move(col));
    }
  }

  const auto allColumns = [&](const std::vector<std::size_t>& order) {
    Matrix x;
    for (const std::size_t b : order) {
      x.insert(x.end(), blocks[b].begin(), blocks[b].end());
    }
    return x;
  };
  std::vector<std::size_t> everyBlock(blocks.size());
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    everyBlock[b] = b;
  }
  const LeastSquares full = leastSquares(allColumns(everyBlock), scores);
  if (full.deficient) {
    const std::string cell = firstEmptyCell(design, data);
    throw DomainError(cell.empty()
                          ? fmt::format("{}: the between-subject design is rank-deficient", kTest)
                          : fmt::format("{}: the between cell {} has no units", kTest, cell));
  }

  // ss[T][B]: the hypothesis sum of squares of B:T, from the effects of B's columns ordered
  // after the columns it is adjusted for.
  std::vector<std::vector<double>> ss(withinTerms.size(), std::vector<double>(blocks.size()));
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    std::vector<std::size_t> order;
    for (std::size_t other = 0; other < blocks.size(); ++other) {
      // Type II adjusts B for the terms that do not contain it; every term contains the
      // intercept, so it (a within term's main effect) is tested alone, as car does.
      const bool keep =
          type == SumOfSquaresType::III || !contains(betweenTerms[other], betweenTerms[b]);
      if (other != b && keep) {
        order.push_back(other);
      }
    }
    order.push_back(b);
    const LeastSquares fit = leastSquares(allColumns(order), scores);
    const std::size_t q = fit.effects.front().size();
    for (std::size_t t = 0; t < withinTerms.size(); ++t) {
      double sum = 0.0;
      for (std::size_t a = offset[t]; a < offset[t] + width[t]; ++a) {
        for (std::size_t j = q - blocks[b].size(); j < q; ++j) {
          sum += fit.effects[a][j] * fit.effects[a][j];
        }
      }
      ss[t][b] = sum;
    }
  }

  FactorialAnova out;
  out.type = type;
  out.units = n;
  out.residualDf = static_cast<double>(n - parameters);
  std::vector<double> ssError(withinTerms.size(), 0.0);
  double ssStrata = 0.0;
  for (std::size_t t = 0; t < withinTerms.size(); ++t) {
    double effects = 0.0;
    for (std::size_t b = t == 0 ? 1 : 0; b < blocks.size(); ++b) {
      effects += ss[t][b];
    }
    for (std::size_t a = offset[t]; a < offset[t] + width[t]; ++a) {
      ssError[t] += full.residualSsp[a][a];
    }
    // Zero up to rounding (exactly additive data leave 1e-29 where 0 is meant): F would be
    // noise over noise. A stratum with no effect in it (the units' stratum of a design with
    // no between factor) tests nothing and may be anything.
    const bool tested = t > 0 || blocks.size() > 1;
    if (tested && ssError[t] <= 1e-12 * (effects + ssError[t])) {
      throw DomainError(fmt::format("{}: the error term of {} is zero (the data have no "
                                    "residual variation there), so F is undefined",
                                    kTest, withinTermName(design, withinTerms[t])));
    }
    ssStrata += ssError[t];
  }
  const double scale2 = scale * scale;
  out.ssBetweenError = ssError[0] * scale2;

  for (std::size_t t = 0; t < withinTerms.size(); ++t) {
    std::optional<detail::Sphericity> sphericity;
    if (width[t] > 1) {
      Matrix e(width[t], Column(width[t]));
      for (std::size_t a = 0; a < width[t]; ++a) {
        for (std::size_t c = 0; c < width[t]; ++c) {
          e[a][c] = full.residualSsp[offset[t] + a][offset[t] + c];
        }
      }
      sphericity = detail::sphericity(e, out.residualDf);
    }
    for (std::size_t b = t == 0 ? 1 : 0; b < blocks.size(); ++b) {
      FactorialEffect e;
      e.between = betweenTerms[b];
      e.within = withinTerms[t];
      const auto d = static_cast<double>(width[t]);
      e.df1 = static_cast<double>(blocks[b].size()) * d;
      e.df2 = out.residualDf * d;
      e.ss = ss[t][b] * scale2;
      e.ssError = ssError[t] * scale2;
      e.f = (ss[t][b] / e.df1) / (ssError[t] / e.df2);
      e.p = fUpperTailP(e.f, e.df1, e.df2);
      e.partialEta2 = ss[t][b] / (ss[t][b] + ssError[t]);
      e.generalizedEta2 = ss[t][b] / (ss[t][b] + ssStrata);
      try {
        e.partialEta2Interval = etaSquaredInterval(e.f, e.df1, e.df2);
      } catch (const DomainError&) {
        // An F beyond the noncentral F's reach keeps its test; the report says why no CI.
      }
      if (design.withinLevels.empty()) {
        const double msError = ssError[t] / e.df2;
        e.partialOmega2 =
            (ss[t][b] - e.df1 * msError) / (ss[t][b] + (static_cast<double>(n) - e.df1) * msError);
      }
      if (sphericity) {
        e.ggEpsilon = sphericity->ggEpsilon;
        e.ggP = fUpperTailP(e.f, *e.ggEpsilon * e.df1, *e.ggEpsilon * e.df2);
        e.mauchlyW = sphericity->mauchlyW;
        e.mauchlyP = sphericity->mauchlyP;
        if (sphericity->hfEpsilon) {
          e.hfEpsilon = *sphericity->hfEpsilon;
          const double used = std::min(1.0, *e.hfEpsilon);
          e.hfP = fUpperTailP(e.f, used * e.df1, used * e.df2);
        }
      }
      out.effects.push_back(std::move(e));
    }
  }
  return out;
}

} // namespace depthcue::analysis
