#include "depthcue/reports/glmm.hpp"

#include "depthcue/analysis/distributions.hpp"
#include "depthcue/analysis/factorial_anova.hpp"
#include "depthcue/core/error.hpp"
#include "depthcue/core/quoted_text.hpp"
#include "depthcue/results/csv_field.hpp"
#include "level_cells.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <map>
#include <numbers>
#include <set>

namespace depthcue::reports {

namespace {

using analysis::GlmmCell;
using analysis::GlmmFit;
using Term = std::vector<std::size_t>;

// z of the 95 % Wald interval.
constexpr double kZ975 = 1.959963984540054;

bool contains(const Term& outer, const Term& inner) {
  return std::includes(outer.begin(), outer.end(), inner.begin(), inner.end());
}

// The treatment-coded columns of a term for a cell at `levels`: one per combination of the
// term's non-reference levels, the first factor varying fastest (R's column order).
struct TermColumns {
  std::vector<std::string> names;
  std::vector<std::vector<std::size_t>> combos; // per column, the level of each term factor
};

TermColumns termColumns(const Term& term, const std::vector<std::string>& factors,
                        const std::vector<std::vector<std::string>>& levels) {
  TermColumns out;
  std::vector<std::size_t> combo(term.size(), 1);
  while (true) {
    std::vector<std::string> parts;
    for (std::size_t i = 0; i < term.size(); ++i) {
      parts.push_back(factors[term[i]] + levels[term[i]][combo[i]]);
    }
    out.names.push_back(fmt::format("{}", fmt::join(parts, ":")));
    out.combos.push_back(combo);
    std::size_t i = 0;
    while (i < term.size() && ++combo[i] == levels[term[i]].size()) {
      combo[i] = 1;
      ++i;
    }
    if (i == term.size()) {
      return out;
    }
  }
}

std::string termName(const Term& term, const std::vector<std::string>& factors) {
  std::vector<std::string> names;
  for (const std::size_t f : term) {
    names.push_back(factors[f]);
  }
  return fmt::format("{}", fmt::join(names, ":"));
}

std::string linkName(analysis::GlmmLink link) {
  return link == analysis::GlmmLink::Logit ? "logit" : "probit";
}

std::string formula(const GlmmReport& r) {
  const std::string fixed =
      r.request.fixed.empty() ? "1" : fmt::format("{}", fmt::join(r.request.fixed, " * "));
  const std::string random = r.request.options.randomSlopes
                                 ? "1 + " + fmt::format("{}", fmt::join(r.request.fixed, " * "))
                                 : "1";
  return fmt::format("{} ~ {} + ({} | {})", r.request.correct, fixed, random, r.request.subject);
}

std::string methodText(const analysis::GlmmOptions& o) {
  return o.quadraturePoints == 1
             ? "Laplace approximation"
             : fmt::format("adaptive Gauss-Hermite quadrature, {} points", o.quadraturePoints);
}

} // namespace

std::optional<analysis::GlmmLink> glmmLinkNamed(std::string_view name) {
  if (name == "logit") {
    return analysis::GlmmLink::Logit;
  }
  if (name == "probit") {
    return analysis::GlmmLink::Probit;
  }
  return std::nullopt;
}

GlmmReport glmmReport(const results::Table& table, const GlmmRequest& request,
                      const std::vector<results::RowFilter>& filters) {
  GlmmReport report;
  report.request = request;
  const std::size_t correctColumn = table.columnIndex(request.correct);
  const bool counted = request.total.has_value();
  const std::size_t totalColumn = counted ? table.columnIndex(*request.total) : 0;
  const std::size_t subjectColumn = table.columnIndex(request.subject);
  std::vector<std::size_t> factorColumns;
  for (const std::string& f : request.fixed) {
    factorColumns.push_back(table.columnIndex(f));
  }
  const std::vector<std::size_t> rows = selectRows(table, filters, report.source);

  struct Trial {
    std::string subject;
    std::vector<std::string> levels;
    double successes, trials;
  };
  std::vector<Trial> trials;
  std::vector<std::set<std::string>> distinct(request.fixed.size());
  for (const std::size_t row : rows) {
    const auto answer = table.number(row, correctColumn);
    const auto total = counted ? table.number(row, totalColumn) : std::optional(1.0);
    bool missing = !answer || !total || results::isMissing(table.cell(row, subjectColumn));
    for (const std::size_t c : factorColumns) {
      missing = missing || results::isMissing(table.cell(row, c));
    }
    if (missing) {
      ++report.excludedMissing;
      continue;
    }
    detail::checkAnswer(table, row, request.correct, correctColumn, *answer, request.total,
                        totalColumn, *total);
    Trial t{std::string(table.cell(row, subjectColumn)), {}, *answer, *total};
    for (std::size_t f = 0; f < factorColumns.size(); ++f) {
      t.levels.emplace_back(table.cell(row, factorColumns[f]));
      distinct[f].insert(t.levels.back());
    }
    trials.push_back(std::move(t));
  }
  for (std::size_t f = 0; f < request.fixed.size(); ++f) {
    report.levels.push_back(detail::orderedLevels(distinct[f]));
    if (report.levels.back().size() < 2) {
      throw InputError(fmt::format(
          "--fixed {} has {} level{} in the selected rows{}; a factor needs at least two",
          quotedText(request.fixed[f]), report.levels.back().size(),
          report.levels.back().size() == 1 ? "" : "s",
          report.levels.back().empty() ? ""
                                       : " (" + quotedShortText(report.levels.back()[0]) + ")"));
    }
  }

  // The design: the intercept, then each term's columns.
  // Every non-empty subset of the factors (R's a * b), the intercept left out.
  std::vector<Term> terms = analysis::factorialTerms(request.fixed.size());
  terms.erase(terms.begin());
  std::vector<TermColumns> columns;
  report.columns = {"(Intercept)"};
  for (const Term& t : terms) {
    columns.push_back(termColumns(t, request.fixed, report.levels));
    report.columns.insert(report.columns.end(), columns.back().names.begin(),
                          columns.back().names.end());
  }

  // Cells: trials of one subject at one combination of levels.
  std::vector<std::map<std::string, std::size_t>> levelIndex(request.fixed.size());
  for (std::size_t f = 0; f < request.fixed.size(); ++f) {
    for (std::size_t l = 0; l < report.levels[f].size(); ++l) {
      levelIndex[f][report.levels[f][l]] = l;
    }
  }
  std::map<std::string, std::size_t> subjectIndex;
  std::map<std::pair<std::size_t, std::vector<std::size_t>>, std::size_t> cellIndex;
  std::vector<GlmmCell> cells;
  std::vector<std::vector<std::size_t>> cellLevels;
  for (const Trial& t : trials) {
    const std::size_t s = subjectIndex.try_emplace(t.subject, subjectIndex.size()).first->second;
    std::vector<std::size_t> levels;
    for (std::size_t f = 0; f < t.levels.size(); ++f) {
      levels.push_back(levelIndex[f].at(t.levels[f]));
    }
    auto [it, added] = cellIndex.try_emplace({s, levels}, cells.size());
    if (added) {
      GlmmCell cell;
      cell.subject = s;
      cells.push_back(cell);
      cellLevels.push_back(levels);
    }
    cells[it->second].successes += t.successes;
    cells[it->second].trials += t.trials;
  }
  if (cells.empty()) {
    throw InputError(fmt::format("no trials left in column {} after excluding missing values",
                                 quotedText(request.correct)));
  }
  report.cells = cells.size();
  // Each cell's full row (the intercept, then every term's columns).
  std::vector<std::vector<std::vector<double>>> blocks(cells.size()); // cell → term → columns
  for (std::size_t c = 0; c < cells.size(); ++c) {
    for (std::size_t t = 0; t < terms.size(); ++t) {
      std::vector<double> values;
      for (const auto& combo : columns[t].combos) {
        bool on = true;
        for (std::size_t i = 0; i < terms[t].size(); ++i) {
          on = on && cellLevels[c][terms[t][i]] == combo[i];
        }
        values.push_back(on ? 1.0 : 0.0);
      }
      blocks[c].push_back(std::move(values));
    }
  }
  const auto withTerms = [&](const std::vector<bool>& keep) {
    std::vector<GlmmCell> out = cells;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      std::vector<double> full{1.0}, x{1.0};
      for (std::size_t t = 0; t < terms.size(); ++t) {
        full.insert(full.end(), blocks[c][t].begin(), blocks[c][t].end());
        if (keep[t]) {
          x.insert(x.end(), blocks[c][t].begin(), blocks[c][t].end());
        }
      }
      out[c].x = std::move(x);
      if (request.options.randomSlopes) {
        out[c].z = std::move(full);
      }
    }
    return out;
  };
  const std::size_t subjects = subjectIndex.size();
  analysis::GlmmOptions fullOptions = request.options;
  fullOptions.columnNames = report.columns;
  std::map<std::vector<bool>, GlmmFit> fits;
  const auto fitOf = [&](const std::vector<bool>& keep) -> const GlmmFit& {
    auto it = fits.find(keep);
    if (it == fits.end()) {
      const bool full = std::all_of(keep.begin(), keep.end(), [](bool k) { return k; });
      it = fits.emplace(keep, analysis::fitGlmm(withTerms(keep), subjects,
                                                full ? fullOptions : request.options))
               .first;
    }
    return it->second;
  };
  report.fit = fitOf(std::vector<bool>(terms.size(), true));

  // Likelihood-ratio tests: term T after the terms that do not contain it.
  for (std::size_t t = 0; request.likelihoodRatioTests && t < terms.size(); ++t) {
    std::vector<bool> without(terms.size(), false);
    for (std::size_t o = 0; o < terms.size(); ++o) {
      without[o] = !contains(terms[o], terms[t]);
    }
    std::vector<bool> with = without;
    with[t] = true;
    const GlmmFit& larger = fitOf(with);
    const GlmmFit& smaller = fitOf(without);
    const double twiceDifference = 2.0 * (larger.logLikelihood - smaller.logLikelihood);
    const double chi = std::max(0.0, twiceDifference);
    GlmmTermTest test;
    // A smaller model that fits better than the larger one is an optimiser's failure, not a
    // chi-squared of 0: say so rather than clamp in silence.
    test.trustworthy = larger.converged && smaller.converged && twiceDifference > -1e-6;
    test.term = termName(terms[t], request.fixed);
    test.df = static_cast<double>(columns[t].names.size());
    test.chiSquare = chi;
    test.p = analysis::chiSquaredUpperP(chi, test.df);
    report.tests.push_back(test);
  }
  return report;
}

Json toJson(const GlmmReport& r) {
  const GlmmFit& f = r.fit;
  Json fixed = Json::array();
  for (std::size_t j = 0; j < r.columns.size(); ++j) {
    fixed.push_back(Json{{"term", r.columns[j]},
                         {"estimate", f.beta[j]},
                         {"se", f.se[j]},
                         {"z", f.z[j]},
                         {"p", f.p[j]},
                         {"ci_low", f.beta[j] - kZ975 * f.se[j]},
                         {"ci_high", f.beta[j] + kZ975 * f.se[j]}});
  }
  Json tests = Json::array();
  for (const GlmmTermTest& t : r.tests) {
    tests.push_back(
        Json{{"term", t.term},
             {"df", t.df},
             {"chi_squared", t.chiSquare},
             {"p", t.p},
             {"trustworthy", t.trustworthy},
             {"apa", fmt::format("chi^2({}) = {:.2f}, {}", human(t.df), t.chiSquare, apaP(t.p))}});
  }
  std::vector<std::string> randomNames = {"(Intercept)"};
  if (r.request.options.randomSlopes) {
    randomNames = r.columns;
  }
  Json levels = Json::object();
  for (std::size_t i = 0; i < r.levels.size(); ++i) {
    levels[r.request.fixed[i]] = r.levels[i];
  }
  return Json{{"correct", r.request.correct},
              {"total", r.request.total ? Json(*r.request.total) : Json(nullptr)},
              {"fixed", r.request.fixed},
              {"subject", r.request.subject},
              {"levels", levels},
              {"link", linkName(r.request.options.link)},
              {"random", r.request.options.randomSlopes ? "slopes" : "intercept"},
              {"quadrature_points", r.request.options.quadraturePoints},
              {"formula", formula(r)},
              {"files", r.source.files},
              {"where", whereJson(r.source.filters)},
              {"rows", r.source.rows},
              {"excluded_missing", r.excludedMissing},
              {"trials", f.trials},
              {"subjects", f.subjects},
              {"cells", r.cells},
              {"loglik", f.logLikelihood},
              {"deviance", f.deviance},
              {"aic", f.aic},
              {"bic", f.bic},
              {"parameters", f.parameters},
              {"converged", f.converged},
              {"singular", f.singular},
              {"hessian_positive_definite", f.hessianPositiveDefinite},
              {"separation", f.separation},
              {"random_effects",
               Json{{"terms", randomNames}, {"covariance", f.covariance}, {"theta", f.theta}}},
              {"fixed_effects", fixed},
              {"lr_tests", tests}};
}

std::string render(const GlmmReport& r, Format format) {
  const GlmmFit& f = r.fit;
  if (format == Format::Json) {
    return jsonText(toJson(r), {"fixed_effects", "lr_tests"});
  }
  if (format == Format::Csv) {
    std::string out = results::csvRecord(std::vector<std::string>{
        "section", "term", "estimate", "se", "z", "p", "ci_low", "ci_high", "df", "chi_squared"});
    for (std::size_t j = 0; j < r.columns.size(); ++j) {
      out += results::csvRecord(std::vector<std::string>{
          "fixed", r.columns[j], exactCsv(f.beta[j]), exactCsv(f.se[j]), exactCsv(f.z[j]),
          exactCsv(f.p[j]), exactCsv(f.beta[j] - kZ975 * f.se[j]),
          exactCsv(f.beta[j] + kZ975 * f.se[j]), "", ""});
    }
    for (const GlmmTermTest& t : r.tests) {
      out += results::csvRecord(std::vector<std::string>{"lr_test", t.term, "", "", "",
                                                         exactCsv(t.p), "", "", exactCsv(t.df),
                                                         exactCsv(t.chiSquare)});
    }
    const std::vector<std::string> randomNames =
        r.request.options.randomSlopes ? r.columns : std::vector<std::string>{"(Intercept)"};
    for (std::size_t i = 0; i < randomNames.size(); ++i) {
      out += results::csvRecord(std::vector<std::string>{"random_variance", randomNames[i],
                                                         exactCsv(f.covariance[i][i]), "", "", "",
                                                         "", "", "", ""});
    }
    out += results::csvRecord(
        std::vector<std::string>{"loglik", "", exactCsv(f.logLikelihood), "", "", "", "", "",
                                 exactCsv(static_cast<double>(f.parameters)), ""});
    return out;
  }
  const bool markdown = format == Format::Markdown;
  const auto table = [&](const Rows& rows) {
    return markdown ? markdownTable(rows) : textTable(rows);
  };
  const auto line = [&](const std::string& text) {
    return (markdown ? markdownCell(text) : text) + "\n";
  };
  std::string out =
      line(fmt::format("Binomial GLMM ({} link, {}): {}", linkName(r.request.options.link),
                       methodText(r.request.options), formula(r)));
  out += line(fmt::format("{} trials in {} cells from {}, {}", human(f.trials), r.cells,
                          counted(f.subjects, "subject"), rowsFromFiles(r.source)));
  out += line(fmt::format("log-likelihood {}, deviance {}, AIC {}, BIC {} ({} parameters){}",
                          human(f.logLikelihood, 10), human(f.deviance, 10), human(f.aic, 10),
                          human(f.bic, 10), f.parameters,
                          f.converged ? "" : "; the optimiser did NOT converge: treat with care"));
  if (f.singular) {
    out += line("singular fit: a random-effect variance is at 0, so the SEs are conditional "
                "on the variance parameters");
  }
  if (!f.hessianPositiveDefinite) {
    out += line("the Hessian at the optimum is not positive definite: no standard errors");
  }
  if (f.separation) {
    out += line("a coefficient lies beyond +-10 on the link scale: a condition at floor or "
                "ceiling (quasi-separation); its SE and Wald z mean little, the "
                "likelihood-ratio test holds");
  }
  out += '\n';
  out += line(fmt::format("Random effects ({}):", r.request.subject));
  const std::vector<std::string> randomNames =
      r.request.options.randomSlopes ? r.columns : std::vector<std::string>{"(Intercept)"};
  Rows random = {{"term", "Variance", "Std.Dev."}};
  if (randomNames.size() > 1) {
    random.front().push_back("Corr");
  }
  for (std::size_t i = 0; i < randomNames.size(); ++i) {
    std::vector<std::string> row = {randomNames[i], human(f.covariance[i][i]),
                                    human(std::sqrt(f.covariance[i][i]))};
    if (randomNames.size() > 1) {
      std::vector<std::string> corr;
      for (std::size_t j = 0; j < i; ++j) {
        const double denominator = std::sqrt(f.covariance[i][i] * f.covariance[j][j]);
        corr.push_back(denominator > 0.0 ? fmt::format("{:.3f}", f.covariance[i][j] / denominator)
                                         : "NA");
      }
      row.push_back(fmt::format("{}", fmt::join(corr, " ")));
    }
    random.push_back(std::move(row));
  }
  out += table(random);
  out += '\n';
  out += line("Fixed effects (Wald z; 95% CI = estimate ± 1.96 SE):");
  Rows fixed = {{"", "Estimate", "Std. Error", "z value", "Pr(>|z|)", "95% CI low", "95% CI high"}};
  for (std::size_t j = 0; j < r.columns.size(); ++j) {
    fixed.push_back({r.columns[j], human(f.beta[j]), human(f.se[j]), human(f.z[j]), humanP(f.p[j]),
                     human(f.beta[j] - kZ975 * f.se[j]), human(f.beta[j] + kZ975 * f.se[j])});
  }
  out += table(fixed);
  if (!r.tests.empty()) {
    out += '\n';
    out += line("Likelihood-ratio tests (each term after the terms that do not contain it):");
    Rows tests = {{"term", "Df", "Chisq", "Pr(>Chisq)"}};
    for (const GlmmTermTest& t : r.tests) {
      tests.push_back(
          {t.term + (t.trustworthy ? "" : " *"), human(t.df), human(t.chiSquare), humanP(t.p)});
    }
    out += table(tests);
    if (std::any_of(r.tests.begin(), r.tests.end(),
                    [](const GlmmTermTest& t) { return !t.trustworthy; })) {
      out += line("* a fit of this test did not converge, or the smaller model fit better: "
                  "the chi-squared is not to be trusted");
    }
    out += '\n';
    out += line("APA:");
    for (const GlmmTermTest& t : r.tests) {
      out += line(
          fmt::format("{}: chi^2({}) = {:.2f}, {}", t.term, human(t.df), t.chiSquare, apaP(t.p)));
    }
  }
  out += '\n';
  out += line(excludedLine(r.excludedMissing));
  return out;
}

} // namespace depthcue::reports
