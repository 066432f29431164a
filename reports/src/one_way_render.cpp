#include "depthcue/reports/one_way.hpp"

#include "depthcue/results/csv_field.hpp"

#include <fmt/format.h>
#include <initializer_list>

namespace depthcue::reports {

namespace {

using analysis::GroupDescriptives;

// One of the tests beyond the ANOVA, under its names in text and in CSV and JSON; empty
// values when it was not asked for (or, with 'all', not computed).
struct TestLine {
  const char* title;
  const char* key;
  std::optional<analysis::VarianceTest> values;
};

std::vector<TestLine> testLines(const OneWayReport& r) {
  std::optional<analysis::VarianceTest> welch;
  if (r.welch) {
    welch = analysis::VarianceTest{r.welch->f, r.welch->df1, r.welch->df2, r.welch->p};
  }
  return {{"Welch's ANOVA", "welch", welch},
          {"Levene (mean)", "levene", r.levene},
          {"Brown-Forsythe (median)", "brown_forsythe", r.brownForsythe}};
}

Rows descriptivesRows(const OneWayReport& r) {
  // Means and their intervals with enough digits to tell the groups apart (data with a large
  // offset differ only far down); spreads at the usual 6.
  std::vector<double> means;
  for (const GroupDescriptives& g : r.groups) {
    means.push_back(g.mean);
  }
  const int digits = distinguishingDigits(means);
  Rows rows = {{r.factor, "n", "mean", "sd", "sem", "95% CI low", "95% CI high"}};
  for (const GroupDescriptives& g : r.groups) {
    rows.push_back({g.name, std::to_string(g.n), human(g.mean, digits), human(g.sd), human(g.sem),
                    human(g.ciLow, digits), human(g.ciHigh, digits)});
  }
  return rows;
}

Rows anovaRows(const OneWayReport& r) {
  const analysis::OneWayAnova& a = r.anova;
  return {{"", "Df", "Sum Sq", "Mean Sq", "F value", "Pr(>F)"},
          {r.factor, human(a.dfBetween), human(a.ssBetween), human(a.msBetween), human(a.f),
           humanP(a.p)},
          {"Residuals", human(a.dfWithin), human(a.ssWithin), human(a.msWithin), "", ""}};
}

// The requested tests' table, empty when none was requested.
Rows testRows(const OneWayReport& r) {
  Rows rows;
  for (const TestLine& t : testLines(r)) {
    if (t.values) {
      rows.push_back({t.title, human(t.values->f), human(t.values->df1), human(t.values->df2),
                      humanP(t.values->p)});
    }
  }
  if (!rows.empty()) {
    rows.insert(rows.begin(), {"test", "F", "df1", "df2", "p"});
  }
  return rows;
}

std::string sourceLine(const OneWayReport& r) {
  std::string line = fmt::format("{} by {}: {}", r.dv, r.factor, rowsFromFiles(r.source));
  if (!r.source.filters.empty()) {
    line += fmt::format(" where {}", filterText(r.source.filters));
  }
  return line;
}

std::string effectLine(const OneWayReport& r) {
  std::string line =
      fmt::format("R^2 = {}, eta^2 = {}, omega^2 = {}, residual SD = {}", human(r.anova.r2),
                  human(r.anova.eta2), human(r.anova.omega2), human(r.anova.residSd));
  if (const auto& ci = r.eta2Interval) {
    line += fmt::format("\npopulation eta^2 (= omega^2): {:g}% CI [{}, {}] from the noncentral F",
                        100.0 * ci->confidence, human(ci->low), human(ci->high));
  }
  return line;
}

std::string apaLine(const OneWayReport& r) {
  const analysis::OneWayAnova& a = r.anova;
  std::string line = fmt::format("F({}, {}) = {:.2f}, {}, eta^2 = {}", human(a.dfBetween),
                                 human(a.dfWithin), a.f, apaP(a.p), apaNumber(a.eta2, 2));
  if (const auto& ci = r.eta2Interval) {
    line += fmt::format(", {:g}% CI [{}, {}]", 100.0 * ci->confidence, apaNumber(ci->low, 2),
                        apaNumber(ci->high, 2));
  }
  return line;
}

std::string_view methodTitle(analysis::PairwiseMethod method) {
  switch (method) {
  case analysis::PairwiseMethod::Tukey:
    return "Tukey HSD (Tukey-Kramer for unequal n)";
  case analysis::PairwiseMethod::GamesHowell:
    return "Games-Howell (each pair's own SE and Welch df)";
  case analysis::PairwiseMethod::PooledT:
    return "pairwise t-tests with the pooled SD";
  case analysis::PairwiseMethod::WelchT:
    return "pairwise Welch t-tests";
  }
  return "pairwise comparisons";
}

std::string_view adjustTitle(analysis::PAdjust adjust) {
  switch (adjust) {
  case analysis::PAdjust::None:
    return "unadjusted";
  case analysis::PAdjust::Bonferroni:
    return "Bonferroni-adjusted";
  case analysis::PAdjust::Holm:
    return "Holm-adjusted";
  case analysis::PAdjust::BenjaminiHochberg:
    return "Benjamini-Hochberg (FDR) adjusted";
  }
  return "adjusted";
}

bool rangeMethod(analysis::PairwiseMethod method) {
  return method == analysis::PairwiseMethod::Tukey ||
         method == analysis::PairwiseMethod::GamesHowell;
}

std::string comparisonsHeading(const OneWayReport& r) {
  const analysis::PairwiseComparisons& c = *r.comparisons;
  const double percent = 100.0 * c.confidence;
  if (rangeMethod(c.method)) {
    std::string line =
        fmt::format("{}; {:g}% simultaneous intervals", methodTitle(c.method), percent);
    if (c.criticalQ) {
      line += fmt::format(", q({:g}%; {}, {}) = {}", percent, r.groups.size(),
                          human(c.pairs.front().df), human(*c.criticalQ));
    }
    return line;
  }
  return fmt::format("{}; {} p over {}; {:g}% intervals per pair, unadjusted",
                     methodTitle(c.method), adjustTitle(c.adjust), counted(c.pairs.size(), "pair"),
                     percent);
}

std::string contrastName(const OneWayReport& r, const analysis::PairComparison& p) {
  return fmt::format("{} - {}", r.groups[p.second].name, r.groups[p.first].name);
}

Rows marginalMeanRows(const OneWayReport& r) {
  std::vector<double> means;
  for (const analysis::MarginalMean& m : r.marginalMeans) {
    means.push_back(m.mean);
  }
  const int digits = distinguishingDigits(means);
  Rows rows = {{r.factor, "n", "emmean", "SE", "df", "95% CI low", "95% CI high"}};
  for (const analysis::MarginalMean& m : r.marginalMeans) {
    rows.push_back({m.name, std::to_string(m.n), human(m.mean, digits), human(m.se), human(m.df),
                    human(m.ciLow, digits), human(m.ciHigh, digits)});
  }
  return rows;
}

Rows pairRows(const OneWayReport& r) {
  const analysis::PairwiseComparisons& c = *r.comparisons;
  const bool range = rangeMethod(c.method);
  Rows rows;
  if (range) {
    rows.push_back({"contrast", "diff", "SE", "q", "df", "lwr", "upr", "p adj"});
  } else {
    rows.push_back({"contrast", "diff", "SE", "t", "df", "lwr", "upr", "p", "p adj"});
  }
  for (const analysis::PairComparison& p : c.pairs) {
    std::vector<std::string> row = {contrastName(r, p), human(p.difference), human(p.se),
                                    human(p.statistic), human(p.df),         human(p.ciLow),
                                    human(p.ciHigh)};
    if (!range) {
      row.push_back(humanP(p.p));
    }
    row.push_back(humanP(p.pAdjusted));
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string text(const OneWayReport& r) {
  std::string out = fmt::format("{}\n\n{}\n", sourceLine(r), textTable(descriptivesRows(r)));
  out += fmt::format("Analysis of variance: {} ~ {}\n", r.dv, r.factor);
  out += textTable(anovaRows(r));
  out += fmt::format("{}\nAPA: {}\n", effectLine(r), apaLine(r));
  if (const Rows rows = testRows(r); !rows.empty()) {
    out += fmt::format("\n{}", textTable(rows));
  }
  for (const std::string& note : r.notes) {
    out += fmt::format("{}\n", note);
  }
  if (r.comparisons) {
    out += fmt::format("\nEstimated marginal means (pooled SE, df {})\n{}", human(r.anova.dfWithin),
                       textTable(marginalMeanRows(r)));
    out += fmt::format("\n{}\n{}", comparisonsHeading(r), textTable(pairRows(r)));
  }
  out += fmt::format("\n{}\n", excludedLine(r.excludedMissing));
  return out;
}

std::string markdown(const OneWayReport& r) {
  std::string out = fmt::format("**{}**\n\n{}\n{}\n{}\n\nAPA: {}\n", markdownCell(sourceLine(r)),
                                markdownTable(descriptivesRows(r)), markdownTable(anovaRows(r)),
                                markdownCell(effectLine(r)), markdownCell(apaLine(r)));
  if (const Rows rows = testRows(r); !rows.empty()) {
    out += fmt::format("\n{}", markdownTable(rows));
  }
  for (const std::string& note : r.notes) {
    out += fmt::format("\n{}\n", markdownCell(note));
  }
  if (r.comparisons) {
    out += fmt::format("\nEstimated marginal means (pooled SE, df {})\n\n{}",
                       human(r.anova.dfWithin), markdownTable(marginalMeanRows(r)));
    out +=
        fmt::format("\n{}\n\n{}", markdownCell(comparisonsHeading(r)), markdownTable(pairRows(r)));
  }
  out += fmt::format("\n{}\n", excludedLine(r.excludedMissing));
  return out;
}

// One CSV record; `cells` are the numeric cells mean, sd, sem, ci_low, ci_high, df1, df2,
// sum_sq, mean_sq, f, p, statistic, p_adjusted in order, those left out at the end (and
// nullopt ones) empty.
std::string csvRecord(std::string section, std::string term, std::string n,
                      std::initializer_list<std::optional<double>> cells) {
  std::vector<std::string> fields = {std::move(section), std::move(term), std::move(n)};
  for (const std::optional<double>& cell : cells) {
    fields.push_back(exactCsv(cell));
  }
  fields.resize(16);
  return results::csvRecord(fields);
}

std::string csv(const OneWayReport& r) {
  const std::vector<std::string> header = {
      "section", "term", "n",      "mean",    "sd", "sem", "ci_low",    "ci_high",
      "df1",     "df2",  "sum_sq", "mean_sq", "f",  "p",   "statistic", "p_adjusted"};
  std::string out = results::csvRecord(header);
  for (const GroupDescriptives& g : r.groups) {
    out +=
        csvRecord("group", g.name, std::to_string(g.n), {g.mean, g.sd, g.sem, g.ciLow, g.ciHigh});
  }
  const analysis::OneWayAnova& a = r.anova;
  out +=
      csvRecord("anova", r.factor, "",
                {{}, {}, {}, {}, {}, a.dfBetween, a.dfWithin, a.ssBetween, a.msBetween, a.f, a.p});
  out += csvRecord("anova", "Residuals", "",
                   {{}, {}, {}, {}, {}, a.dfWithin, {}, a.ssWithin, a.msWithin});
  for (const TestLine& t : testLines(r)) {
    if (const auto& v = t.values) {
      out +=
          csvRecord(t.key, r.factor, "", {{}, {}, {}, {}, {}, v->df1, v->df2, {}, {}, v->f, v->p});
    }
  }
  if (const auto& ci = r.eta2Interval) {
    out += csvRecord("eta2_interval", r.factor, "", {{}, {}, {}, ci->low, ci->high});
  }
  for (const analysis::MarginalMean& m : r.marginalMeans) {
    out += csvRecord("emmean", m.name, std::to_string(m.n),
                     {m.mean, {}, m.se, m.ciLow, m.ciHigh, m.df});
  }
  if (r.comparisons) {
    const std::string section =
        fmt::format("pair_{}", analysis::pairwiseMethodName(r.comparisons->method));
    for (const analysis::PairComparison& p : r.comparisons->pairs) {
      out += csvRecord(section, contrastName(r, p), "",
                       {p.difference,
                        {},
                        p.se,
                        p.ciLow,
                        p.ciHigh,
                        p.df,
                        {},
                        {},
                        {},
                        {},
                        p.p,
                        p.statistic,
                        p.pAdjusted});
    }
  }
  out += csvRecord("excluded_missing", "", std::to_string(r.excludedMissing), {});
  return out;
}

Json testJson(const std::optional<analysis::VarianceTest>& t) {
  if (!t) {
    return nullptr;
  }
  return Json{{"f", t->f}, {"df1", t->df1}, {"df2", t->df2}, {"p", t->p}};
}

} // namespace

Json toJson(const OneWayReport& r) {
  const Json where = whereJson(r.source.filters);
  Json groups = Json::array();
  for (const GroupDescriptives& g : r.groups) {
    groups.push_back(Json{{"name", g.name},
                          {"n", g.n},
                          {"mean", g.mean},
                          {"sd", orNull(g.sd)},
                          {"sem", orNull(g.sem)},
                          {"ci_low", orNull(g.ciLow)},
                          {"ci_high", orNull(g.ciHigh)}});
  }
  const analysis::OneWayAnova& a = r.anova;
  Json json = {{"dv", r.dv},
               {"factor", r.factor},
               {"files", r.source.files},
               {"where", where},
               {"rows", r.source.rows},
               {"excluded_missing", r.excludedMissing},
               {"groups", groups},
               {"anova", Json{{"df_between", a.dfBetween},
                              {"df_within", a.dfWithin},
                              {"ss_between", a.ssBetween},
                              {"ss_within", a.ssWithin},
                              {"ms_between", a.msBetween},
                              {"ms_within", a.msWithin},
                              {"f", a.f},
                              {"p", a.p},
                              {"r2", a.r2},
                              {"eta2", a.eta2},
                              {"omega2", a.omega2},
                              {"resid_sd", a.residSd}}}};
  for (const TestLine& t : testLines(r)) {
    json[t.key] = testJson(t.values);
  }
  json["notes"] = r.notes;
  if (const auto& ci = r.eta2Interval) {
    json["eta2_interval"] = Json{{"confidence", ci->confidence},
                                 {"ncp_low", ci->ncpLow},
                                 {"ncp_high", ci->ncpHigh},
                                 {"low", ci->low},
                                 {"high", ci->high}};
  } else {
    json["eta2_interval"] = nullptr;
  }
  json["apa"] = apaLine(r);
  Json means = Json::array();
  for (const analysis::MarginalMean& m : r.marginalMeans) {
    means.push_back(Json{{"name", m.name},
                         {"n", m.n},
                         {"emmean", m.mean},
                         {"se", m.se},
                         {"df", m.df},
                         {"ci_low", m.ciLow},
                         {"ci_high", m.ciHigh}});
  }
  json["marginal_means"] = means;
  Json pairs = Json::array();
  if (const auto& c = r.comparisons) {
    json["post_hoc"] = Json{{"method", analysis::pairwiseMethodName(c->method)},
                            {"adjust", analysis::pAdjustName(c->adjust)},
                            {"confidence", c->confidence},
                            {"critical_q", orNull(c->criticalQ)}};
    for (const analysis::PairComparison& p : c->pairs) {
      pairs.push_back(Json{{"first", r.groups[p.first].name},
                           {"second", r.groups[p.second].name},
                           {"difference", p.difference},
                           {"se", p.se},
                           {"statistic", p.statistic},
                           {"df", p.df},
                           {"p", p.p},
                           {"p_adjusted", p.pAdjusted},
                           {"ci_low", orNull(p.ciLow)},
                           {"ci_high", orNull(p.ciHigh)}});
    }
  } else {
    json["post_hoc"] = nullptr;
  }
  json["pairs"] = pairs;
  return json;
}

std::string render(const OneWayReport& report, Format format) {
  switch (format) {
  case Format::Text:
    return text(report);
  case Format::Markdown:
    return markdown(report);
  case Format::Csv:
    return csv(report);
  case Format::Json:
    break;
  }
  return jsonText(toJson(report), {"groups", "marginal_means", "pairs"});
}

} // namespace depthcue::reports
