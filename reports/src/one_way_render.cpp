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
  return fmt::format("R^2 = {}, eta^2 = {}, omega^2 = {}, residual SD = {}", human(r.anova.r2),
                     human(r.anova.eta2), human(r.anova.omega2), human(r.anova.residSd));
}

std::string text(const OneWayReport& r) {
  std::string out = fmt::format("{}\n\n{}\n", sourceLine(r), textTable(descriptivesRows(r)));
  out += fmt::format("Analysis of variance: {} ~ {}\n", r.dv, r.factor);
  out += textTable(anovaRows(r));
  out += fmt::format("{}\n", effectLine(r));
  if (const Rows rows = testRows(r); !rows.empty()) {
    out += fmt::format("\n{}", textTable(rows));
  }
  for (const std::string& note : r.notes) {
    out += fmt::format("{}\n", note);
  }
  out += fmt::format("\n{}\n", excludedLine(r.excludedMissing));
  return out;
}

std::string markdown(const OneWayReport& r) {
  std::string out =
      fmt::format("**{}**\n\n{}\n{}\n{}\n", markdownCell(sourceLine(r)),
                  markdownTable(descriptivesRows(r)), markdownTable(anovaRows(r)), effectLine(r));
  if (const Rows rows = testRows(r); !rows.empty()) {
    out += fmt::format("\n{}", markdownTable(rows));
  }
  for (const std::string& note : r.notes) {
    out += fmt::format("\n{}\n", markdownCell(note));
  }
  out += fmt::format("\n{}\n", excludedLine(r.excludedMissing));
  return out;
}

// One CSV record; `cells` are the numeric cells mean, sd, sem, ci_low, ci_high, df1, df2,
// sum_sq, mean_sq, f, p in order, those left out at the end (and nullopt ones) empty.
std::string csvRecord(std::string section, std::string term, std::string n,
                      std::initializer_list<std::optional<double>> cells) {
  std::vector<std::string> fields = {std::move(section), std::move(term), std::move(n)};
  for (const std::optional<double>& cell : cells) {
    fields.push_back(exactCsv(cell));
  }
  fields.resize(14);
  return results::csvRecord(fields);
}

std::string csv(const OneWayReport& r) {
  const std::vector<std::string> header = {"section", "term",    "n",       "mean", "sd",
                                           "sem",     "ci_low",  "ci_high", "df1",  "df2",
                                           "sum_sq",  "mean_sq", "f",       "p"};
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
  return jsonText(toJson(report), {"groups"});
}

} // namespace depthcue::reports
