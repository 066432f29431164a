#include "command_list.hpp"

#include "depthcue/analysis/anova.hpp"
#include "depthcue/analysis/descriptives.hpp"
#include "depthcue/analysis/psychometric.hpp"
#include "depthcue/analysis/variance_tests.hpp"
#include "depthcue/core/error.hpp"
#include "depthcue/core/json_text.hpp"
#include "depthcue/core/quoted_text.hpp"
#include "depthcue/results/csv_field.hpp"
#include "depthcue/results/pooling.hpp"
#include "depthcue/results/row_selection.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace depthcue::app {

namespace {

using analysis::Group;
using analysis::GroupDescriptives;
using results::Table;

enum class Format { Text, Json, Csv, Markdown };

Format parseFormat(Args& args) {
  const std::string text = args.option("format").value_or("text");
  if (text == "text") {
    return Format::Text;
  }
  if (text == "json") {
    return Format::Json;
  }
  if (text == "csv") {
    return Format::Csv;
  }
  if (text == "markdown") {
    return Format::Markdown;
  }
  args.fail(fmt::format("--format {}: expected text, json, csv or markdown", quotedText(text)));
}

// ---- number and string formatting ------------------------------------------------------------

// Human-readable: 6 significant digits, as a statistics package prints a table.
std::string human(double x) {
  if (std::isinf(x)) {
    return x > 0 ? "Inf" : "-Inf";
  }
  return fmt::format("{:.6g}", x);
}
std::string human(const std::optional<double>& x) {
  return x ? human(*x) : "NA";
}
std::string humanP(double p) {
  return p < 2.2e-16 ? "< 2.2e-16" : fmt::format("{:.5g}", p);
}

// Round-trip: 17 significant digits. JSON has no infinity, so +inf is the string "inf";
// an undefined quantity is null (docs/analyze-json.md).
std::string exactJson(double x) {
  if (std::isnan(x)) {
    return "null";
  }
  if (std::isinf(x)) {
    return x > 0 ? "\"inf\"" : "\"-inf\"";
  }
  return fmt::format("{:.17g}", x);
}
std::string exactJson(const std::optional<double>& x) {
  return x ? exactJson(*x) : "null";
}
// CSV cells: 17 digits, "inf" for infinity and empty for undefined (our reader's missing).
std::string exactCsv(double x) {
  if (std::isinf(x)) {
    return x > 0 ? "inf" : "-inf";
  }
  return std::isnan(x) ? "" : fmt::format("{:.17g}", x);
}
std::string exactCsv(const std::optional<double>& x) {
  return x ? exactCsv(*x) : "";
}

std::string jsonStringArray(const std::vector<std::string>& items) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) {
    out += (i ? ", " : "") + jsonString(items[i]);
  }
  return out + "]";
}

std::string csvLine(const std::vector<std::string>& fields) {
  return results::csvRecord(fields);
}

// A text table: the first column left-aligned, the others right-aligned, two spaces apart.
std::string textTable(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> width;
  for (const auto& row : rows) {
    width.resize(std::max(width.size(), row.size()), 0);
    for (std::size_t c = 0; c < row.size(); ++c) {
      width[c] = std::max(width[c], row[c].size());
    }
  }
  std::string out;
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (c == 0) {
        line += fmt::format("{:<{}}", row[c], width[c]);
      } else {
        line += fmt::format("  {:>{}}", row[c], width[c]);
      }
    }
    while (!line.empty() && line.back() == ' ') {
      line.pop_back();
    }
    out += line + "\n";
  }
  return out;
}

std::string markdownCell(std::string text) {
  std::string out;
  for (char c : text) {
    if (c == '|') {
      out += "\\|";
    } else if (c == '\n' || c == '\r') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

// A markdown table; the first row is the header, the first column left-aligned.
std::string markdownTable(const std::vector<std::vector<std::string>>& rows) {
  std::string out;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    out += "|";
    for (const std::string& cell : rows[r]) {
      out += fmt::format(" {} |", markdownCell(cell));
    }
    out += "\n";
    if (r == 0) {
      out += "|";
      for (std::size_t c = 0; c < rows[r].size(); ++c) {
        out += c == 0 ? " :--- |" : " ---: |";
      }
      out += "\n";
    }
  }
  return out;
}

std::vector<results::RowFilter> parseFilters(Args& args) {
  std::vector<results::RowFilter> filters;
  for (const std::string& text : args.options("where")) {
    try {
      filters.push_back(results::parseRowFilter(text));
    } catch (const UsageError& e) {
      args.fail(e.what());
    }
  }
  return filters;
}

std::string filterText(const std::vector<results::RowFilter>& filters) {
  std::string text;
  for (const auto& f : filters) {
    text += fmt::format("{}{}={}", text.empty() ? "" : ", ", escapedText(f.column),
                        escapedText(f.value));
  }
  return text;
}

std::vector<std::size_t> selectedRows(const Table& table,
                                      const std::vector<results::RowFilter>& filters) {
  std::vector<std::size_t> rows = results::selectRows(table, filters);
  if (rows.empty()) {
    if (filters.empty()) {
      throw InputError(fmt::format("{}: no data rows", table.files().front()));
    }
    throw InputError(fmt::format("no rows match --where {}", filterText(filters)));
  }
  return rows;
}

// ---- one-way analysis ------------------------------------------------------------------------

struct TestChoice {
  bool welch = false, levene = false, brownForsythe = false;
  bool all = false; // with 'all', a test the data do not admit is noted instead of failing
};

TestChoice parseTest(Args& args) {
  const std::string text = args.option("test").value_or("anova");
  TestChoice choice;
  if (text == "anova") {
  } else if (text == "welch") {
    choice.welch = true;
  } else if (text == "levene") {
    choice.levene = true;
  } else if (text == "brown-forsythe") {
    choice.brownForsythe = true;
  } else if (text == "all") {
    choice = TestChoice{true, true, true, true};
  } else {
    args.fail(fmt::format("--test {}: expected anova, welch, levene, brown-forsythe or all",
                          quotedText(text)));
  }
  return choice;
}

struct OneWayReport {
  std::string dv, factor;
  std::vector<std::string> files;
  std::vector<results::RowFilter> filters;
  std::size_t rows = 0; // selected rows, before excluding missing values
  std::size_t excludedMissing = 0;
  std::vector<GroupDescriptives> groups;
  analysis::OneWayAnova anova;
  std::optional<analysis::WelchAnova> welch;
  std::optional<analysis::VarianceTest> levene, brownForsythe;
  std::vector<std::string> notes;
};

// Runs `test` when asked; with --test all a DomainError becomes a note instead of a failure.
template <typename Result, typename Test>
std::optional<Result> optionalTest(bool wanted, bool all, Test&& test,
                                   std::vector<std::string>& notes) {
  if (!wanted) {
    return std::nullopt;
  }
  if (!all) {
    return test();
  }
  try {
    return test();
  } catch (const DomainError& e) {
    notes.push_back(fmt::format("not computed: {}", e.what()));
    return std::nullopt;
  }
}

OneWayReport oneWay(const Table& table, const std::string& dv, const std::string& factor,
                    const std::vector<results::RowFilter>& filters, const TestChoice& choice) {
  OneWayReport report;
  report.dv = dv;
  report.factor = factor;
  report.files = table.files();
  report.filters = filters;
  const std::size_t dvColumn = table.columnIndex(dv);
  const std::size_t factorColumn = table.columnIndex(factor);
  const std::vector<std::size_t> rows = selectedRows(table, filters);
  report.rows = rows.size();

  const results::Grouping grouping = results::groupRows(table, rows, factorColumn);
  report.excludedMissing = grouping.missing.size();
  std::vector<Group> groups;
  for (const results::RowGroup& g : grouping.groups) {
    results::NumericColumn column = results::numericColumn(table, g.rows, dvColumn);
    report.excludedMissing += column.missing;
    if (column.values.empty()) {
      throw InputError(fmt::format("{} {} has no value of {} left after excluding {} missing",
                                   escapedText(factor), quotedText(g.level), quotedText(dv),
                                   column.missing));
    }
    groups.push_back(Group{g.level, std::move(column.values)});
  }
  if (groups.size() < 2) {
    throw InputError(fmt::format(
        "factor {} has {} level{} in the selected rows; a one-way ANOVA needs at least two",
        quotedText(factor), groups.size(),
        groups.size() == 1 ? fmt::format(" ({})", quotedText(groups.front().name)) : "s"));
  }
  for (const Group& g : groups) {
    report.groups.push_back(analysis::describe(g));
  }
  report.anova = analysis::oneWayAnova(groups);
  report.welch = optionalTest<analysis::WelchAnova>(
      choice.welch, choice.all, [&] { return analysis::welchAnova(groups); }, report.notes);
  report.levene = optionalTest<analysis::VarianceTest>(
      choice.levene, choice.all, [&] { return analysis::leveneTest(groups); }, report.notes);
  report.brownForsythe = optionalTest<analysis::VarianceTest>(
      choice.brownForsythe, choice.all, [&] { return analysis::brownForsytheTest(groups); },
      report.notes);
  return report;
}

std::vector<std::vector<std::string>> descriptivesRows(const OneWayReport& r) {
  std::vector<std::vector<std::string>> rows = {
      {r.factor, "n", "mean", "sd", "sem", "95% CI low", "95% CI high"}};
  for (const GroupDescriptives& g : r.groups) {
    rows.push_back({g.name, std::to_string(g.n), human(g.mean), human(g.sd), human(g.sem),
                    human(g.ciLow), human(g.ciHigh)});
  }
  return rows;
}

std::vector<std::vector<std::string>> anovaRows(const OneWayReport& r) {
  const analysis::OneWayAnova& a = r.anova;
  return {{"", "Df", "Sum Sq", "Mean Sq", "F value", "Pr(>F)"},
          {r.factor, human(a.dfBetween), human(a.ssBetween), human(a.msBetween), human(a.f),
           humanP(a.p)},
          {"Residuals", human(a.dfWithin), human(a.ssWithin), human(a.msWithin), "", ""}};
}

std::vector<std::vector<std::string>> testRows(const OneWayReport& r) {
  std::vector<std::vector<std::string>> rows;
  auto add = [&](const char* name, double f, double df1, double df2, double p) {
    rows.push_back({name, human(f), human(df1), human(df2), humanP(p)});
  };
  if (r.welch) {
    add("Welch's ANOVA", r.welch->f, r.welch->df1, r.welch->df2, r.welch->p);
  }
  if (r.levene) {
    add("Levene (mean)", r.levene->f, r.levene->df1, r.levene->df2, r.levene->p);
  }
  if (r.brownForsythe) {
    add("Brown-Forsythe (median)", r.brownForsythe->f, r.brownForsythe->df1, r.brownForsythe->df2,
        r.brownForsythe->p);
  }
  if (!rows.empty()) {
    rows.insert(rows.begin(), {"test", "F", "df1", "df2", "p"});
  }
  return rows;
}

std::string sourceLine(const OneWayReport& r) {
  std::string line =
      fmt::format("{} by {}: {} row{} from {} file{}", r.dv, r.factor, r.rows,
                  r.rows == 1 ? "" : "s", r.files.size(), r.files.size() == 1 ? "" : "s");
  if (!r.filters.empty()) {
    line += fmt::format(" where {}", filterText(r.filters));
  }
  return line;
}

std::string effectLine(const OneWayReport& r) {
  return fmt::format("R^2 = {}, eta^2 = {}, omega^2 = {}, residual SD = {}", human(r.anova.r2),
                     human(r.anova.eta2), human(r.anova.omega2), human(r.anova.residSd));
}

std::string missingLine(const OneWayReport& r) {
  return fmt::format("Excluded for missing values (empty or NA): {} row{}", r.excludedMissing,
                     r.excludedMissing == 1 ? "" : "s");
}

std::string oneWayText(const OneWayReport& r) {
  std::string out = fmt::format("{}\n\n{}\n", sourceLine(r), textTable(descriptivesRows(r)));
  out += fmt::format("Analysis of variance: {} ~ {}\n", r.dv, r.factor);
  out += textTable(anovaRows(r));
  out += fmt::format("{}\n", effectLine(r));
  if (const auto rows = testRows(r); !rows.empty()) {
    out += fmt::format("\n{}", textTable(rows));
  }
  for (const std::string& note : r.notes) {
    out += fmt::format("{}\n", note);
  }
  out += fmt::format("\n{}\n", missingLine(r));
  return out;
}

std::string oneWayMarkdown(const OneWayReport& r) {
  std::string out =
      fmt::format("**{}**\n\n{}\n{}\n{}\n", markdownCell(sourceLine(r)),
                  markdownTable(descriptivesRows(r)), markdownTable(anovaRows(r)), effectLine(r));
  if (const auto rows = testRows(r); !rows.empty()) {
    out += fmt::format("\n{}", markdownTable(rows));
  }
  for (const std::string& note : r.notes) {
    out += fmt::format("\n{}\n", markdownCell(note));
  }
  out += fmt::format("\n{}\n", missingLine(r));
  return out;
}

std::string oneWayCsv(const OneWayReport& r) {
  std::string out = csvLine({"section", "term", "n", "mean", "sd", "sem", "ci_low", "ci_high",
                             "df1", "df2", "sum_sq", "mean_sq", "f", "p"});
  for (const GroupDescriptives& g : r.groups) {
    out +=
        csvLine({"group", g.name, std::to_string(g.n), exactCsv(g.mean), exactCsv(g.sd),
                 exactCsv(g.sem), exactCsv(g.ciLow), exactCsv(g.ciHigh), "", "", "", "", "", ""});
  }
  const analysis::OneWayAnova& a = r.anova;
  out += csvLine({"anova", r.factor, "", "", "", "", "", "", exactCsv(a.dfBetween),
                  exactCsv(a.dfWithin), exactCsv(a.ssBetween), exactCsv(a.msBetween), exactCsv(a.f),
                  exactCsv(a.p)});
  out += csvLine({"anova", "Residuals", "", "", "", "", "", "", exactCsv(a.dfWithin), "",
                  exactCsv(a.ssWithin), exactCsv(a.msWithin), "", ""});
  auto test = [&](const char* section, double f, double df1, double df2, double p) {
    out += csvLine({section, r.factor, "", "", "", "", "", "", exactCsv(df1), exactCsv(df2), "", "",
                    exactCsv(f), exactCsv(p)});
  };
  if (r.welch) {
    test("welch", r.welch->f, r.welch->df1, r.welch->df2, r.welch->p);
  }
  if (r.levene) {
    test("levene", r.levene->f, r.levene->df1, r.levene->df2, r.levene->p);
  }
  if (r.brownForsythe) {
    test("brown_forsythe", r.brownForsythe->f, r.brownForsythe->df1, r.brownForsythe->df2,
         r.brownForsythe->p);
  }
  out += csvLine({"excluded_missing", "", std::to_string(r.excludedMissing), "", "", "", "", "", "",
                  "", "", "", "", ""});
  return out;
}

std::string testJson(const std::optional<analysis::VarianceTest>& t) {
  if (!t) {
    return "null";
  }
  return fmt::format("{{\"f\": {}, \"df1\": {}, \"df2\": {}, \"p\": {}}}", exactJson(t->f),
                     exactJson(t->df1), exactJson(t->df2), exactJson(t->p));
}

std::string oneWayJson(const OneWayReport& r) {
  std::string out = "{\n";
  out += fmt::format("  \"dv\": {},\n  \"factor\": {},\n  \"files\": {},\n", jsonString(r.dv),
                     jsonString(r.factor), jsonStringArray(r.files));
  out += "  \"where\": [";
  for (std::size_t i = 0; i < r.filters.size(); ++i) {
    out += fmt::format("{}{{\"column\": {}, \"value\": {}}}", i ? ", " : "",
                       jsonString(r.filters[i].column), jsonString(r.filters[i].value));
  }
  out += fmt::format("],\n  \"rows\": {},\n  \"excluded_missing\": {},\n  \"groups\": [\n", r.rows,
                     r.excludedMissing);
  for (std::size_t i = 0; i < r.groups.size(); ++i) {
    const GroupDescriptives& g = r.groups[i];
    out +=
        fmt::format("    {{\"name\": {}, \"n\": {}, \"mean\": {}, \"sd\": {}, \"sem\": {}, "
                    "\"ci_low\": {}, \"ci_high\": {}}}{}\n",
                    jsonString(g.name), g.n, exactJson(g.mean), exactJson(g.sd), exactJson(g.sem),
                    exactJson(g.ciLow), exactJson(g.ciHigh), i + 1 < r.groups.size() ? "," : "");
  }
  const analysis::OneWayAnova& a = r.anova;
  out += "  ],\n";
  out += fmt::format("  \"anova\": {{\"df_between\": {}, \"df_within\": {}, \"ss_between\": {}, "
                     "\"ss_within\": {}, \"ms_between\": {}, \"ms_within\": {}, \"f\": {}, "
                     "\"p\": {}, \"r2\": {}, \"eta2\": {}, \"omega2\": {}, \"resid_sd\": {}}},\n",
                     exactJson(a.dfBetween), exactJson(a.dfWithin), exactJson(a.ssBetween),
                     exactJson(a.ssWithin), exactJson(a.msBetween), exactJson(a.msWithin),
                     exactJson(a.f), exactJson(a.p), exactJson(a.r2), exactJson(a.eta2),
                     exactJson(a.omega2), exactJson(a.residSd));
  std::optional<analysis::VarianceTest> welch;
  if (r.welch) {
    welch = analysis::VarianceTest{r.welch->f, r.welch->df1, r.welch->df2, r.welch->p};
  }
  out += fmt::format("  \"welch\": {},\n  \"levene\": {},\n  \"brown_forsythe\": {},\n",
                     testJson(welch), testJson(r.levene), testJson(r.brownForsythe));
  out += fmt::format("  \"notes\": {}\n}}\n", jsonStringArray(r.notes));
  return out;
}

// ---- psychometric fits -----------------------------------------------------------------------

struct FitRequest {
  std::string level, correct;
  std::optional<std::string> total; // with it, `correct` counts the correct trials of a row
  std::optional<std::string> by;
  analysis::PsychometricOptions options;
  std::string functionName;
};

struct FitResult {
  std::string group;
  analysis::PsychometricFit fit;
};

struct FitReport {
  FitRequest request;
  std::vector<std::string> files;
  std::vector<results::RowFilter> filters;
  std::size_t rows = 0;
  std::size_t excludedMissing = 0;
  std::vector<FitResult> fits;
};

FitRequest parseFitRequest(Args& args) {
  FitRequest request;
  auto level = args.option("level");
  auto correct = args.option("correct");
  if (!level) {
    args.fail("missing --level COLUMN (the stimulus level of each trial)");
  }
  if (!correct) {
    args.fail("missing --correct COLUMN (1 for a correct answer, 0 otherwise)");
  }
  request.level = *level;
  request.correct = *correct;
  request.total = args.option("total");
  request.by = args.option("by");
  analysis::PsychometricOptions& o = request.options;
  request.functionName = args.option("function").value_or("gauss");
  if (request.functionName == "gauss") {
    o.shape = analysis::PsychometricShape::Gauss;
  } else if (request.functionName == "logistic") {
    o.shape = analysis::PsychometricShape::Logistic;
  } else if (request.functionName == "weibull") {
    o.shape = analysis::PsychometricShape::Weibull;
  } else {
    args.fail(fmt::format("--function {}: expected gauss, logistic or weibull",
                          quotedText(request.functionName)));
  }
  auto rate = [&](std::string_view name, double& value, bool& isFree) {
    if (auto text = args.option(name)) {
      if (*text == "free") {
        isFree = true;
      } else {
        value = args.toReal(*text, fmt::format("--{}", name));
        if (value < 0.0 || value >= 1.0) {
          args.fail(fmt::format("--{} {}: expected a rate in [0, 1) or 'free'", name, *text));
        }
      }
    }
  };
  rate("guess", o.guess, o.guessFree);
  rate("lapse", o.lapse, o.lapseFree);
  if (auto text = args.option("lapse-max")) {
    if (!o.lapseFree) {
      args.fail(
          fmt::format("--lapse-max {}: only with --lapse free (it bounds the free lapse)", *text));
    }
    o.lapseMax = args.toReal(*text, "--lapse-max");
    if (!(o.lapseMax > 0.0 && o.lapseMax < 1.0)) {
      args.fail(fmt::format("--lapse-max {}: expected a rate in (0, 1)", *text));
    }
  }
  if (o.lapseFree && o.lapse > o.lapseMax) {
    o.lapse = 0.0;
  }
  if (auto n = args.integer("bootstrap")) {
    if (*n < 0 || *n == 1) {
      args.fail(fmt::format("--bootstrap {}: expected 0 (none) or at least 2 samples", *n));
    }
    o.bootstrapSamples = static_cast<std::size_t>(*n);
  }
  if (auto seed = args.integer("seed")) {
    if (*seed < 0) {
      args.fail(fmt::format("--seed {}: expected a non-negative integer", *seed));
    }
    o.bootstrapSeed = static_cast<std::uint64_t>(*seed);
  }
  if (auto p = args.number("threshold")) {
    if (*p <= 0.0 || *p >= 1.0) {
      args.fail(fmt::format("--threshold {}: expected a proportion correct in (0, 1)", *p));
    }
    o.thresholdProportion = *p;
  }
  return request;
}

// Per-level counts of one group's rows: trial rows (level, 0/1 correct) or, with --total,
// count rows (level, correct trials, trials); rows with a missing cell are counted in
// `excludedMissing`.
std::vector<analysis::LevelCount> groupCounts(const Table& table, const FitRequest& request,
                                              const std::vector<std::size_t>& rows,
                                              std::size_t& excludedMissing) {
  const std::size_t levelColumn = table.columnIndex(request.level);
  const std::size_t correctColumn = table.columnIndex(request.correct);
  // A plain index and a flag (an optional index trips GCC's maybe-uninitialized warning).
  const bool counted = request.total.has_value();
  const std::size_t totalColumn = counted ? table.columnIndex(*request.total) : 0;
  std::map<double, analysis::LevelCount> counts;
  for (std::size_t row : rows) {
    const auto level = table.number(row, levelColumn);
    const auto answer = table.number(row, correctColumn);
    const auto total = counted ? table.number(row, totalColumn) : std::optional(1.0);
    if (!level || !answer || !total) {
      ++excludedMissing;
      continue;
    }
    if (!counted && *answer != 0.0 && *answer != 1.0) {
      throw InputError(fmt::format("{}: column {}: {} is not 0 or 1", table.location(row),
                                   quotedText(request.correct),
                                   quotedText(table.cell(row, correctColumn))));
    }
    // Counts are whole numbers below 2^53, where a double holds every integer exactly.
    constexpr double kMaxCount = 9007199254740992.0;
    if (counted && !(*total >= 1.0 && *total <= kMaxCount && *total == std::floor(*total))) {
      throw InputError(fmt::format("{}: column {}: {} is not a whole number of trials >= 1",
                                   table.location(row), quotedText(*request.total),
                                   quotedText(table.cell(row, totalColumn))));
    }
    if (counted && !(*answer >= 0.0 && *answer == std::floor(*answer))) {
      throw InputError(fmt::format("{}: column {}: {} is not a whole number of correct trials",
                                   table.location(row), quotedText(request.correct),
                                   quotedText(table.cell(row, correctColumn))));
    }
    if (counted && *answer > *total) {
      throw InputError(fmt::format("{}: column {}: {} correct trials exceed the {} trials in "
                                   "column {}",
                                   table.location(row), quotedText(request.correct),
                                   table.cell(row, correctColumn), table.cell(row, totalColumn),
                                   quotedText(*request.total)));
    }
    analysis::LevelCount& c = counts[*level];
    c.level = *level;
    c.correct += static_cast<std::size_t>(*answer);
    c.total += static_cast<std::size_t>(*total);
  }
  std::vector<analysis::LevelCount> out;
  out.reserve(counts.size());
  for (const auto& [level, count] : counts) {
    out.push_back(count);
  }
  return out;
}

FitReport fitGroups(const Table& table, const FitRequest& request,
                    const std::vector<results::RowFilter>& filters) {
  FitReport report;
  report.request = request;
  report.files = table.files();
  report.filters = filters;
  // Unknown columns are reported before anything else.
  table.columnIndex(request.level);
  table.columnIndex(request.correct);
  if (request.total) {
    table.columnIndex(*request.total);
  }
  const std::vector<std::size_t> rows = selectedRows(table, filters);
  report.rows = rows.size();

  std::vector<results::RowGroup> groups;
  if (request.by) {
    results::Grouping grouping = results::groupRows(table, rows, table.columnIndex(*request.by));
    report.excludedMissing += grouping.missing.size();
    groups = std::move(grouping.groups);
  } else {
    groups.push_back(results::RowGroup{"all", rows});
  }
  for (const results::RowGroup& g : groups) {
    const std::vector<analysis::LevelCount> counts =
        groupCounts(table, request, g.rows, report.excludedMissing);
    if (counts.empty()) {
      throw InputError(fmt::format("group {} has no {} left after excluding missing values",
                                   quotedText(g.level), request.total ? "row" : "trial"));
    }
    try {
      report.fits.push_back(FitResult{g.level, analysis::fitPsychometric(counts, request.options)});
    } catch (const DomainError& e) {
      throw DomainError(fmt::format("group {}: {}", quotedText(g.level), e.what()));
    }
  }
  return report;
}

std::vector<std::vector<std::string>> fitRows(const FitReport& r) {
  std::vector<std::vector<std::string>> rows = {{"group", "n", "mu", "sigma", "guess", "lapse",
                                                 "threshold", "slope", "loglik", "deviance",
                                                 "converged"}};
  for (const FitResult& f : r.fits) {
    rows.push_back({f.group, std::to_string(f.fit.trials), human(f.fit.mu), human(f.fit.sigma),
                    human(f.fit.guess), human(f.fit.lapse), human(f.fit.threshold),
                    human(f.fit.slopeAtThreshold), human(f.fit.logLikelihood),
                    human(f.fit.deviance), f.fit.converged ? "yes" : "no"});
  }
  return rows;
}

std::vector<std::vector<std::string>> fitCiRows(const FitReport& r) {
  const int percent = static_cast<int>(std::lround(r.request.options.ciLevel * 100));
  std::vector<std::vector<std::string>> rows = {{"group", fmt::format("mu {}% CI", percent),
                                                 fmt::format("sigma {}% CI", percent),
                                                 fmt::format("threshold {}% CI", percent)}};
  auto interval = [](const std::optional<analysis::Interval>& i) {
    return i ? fmt::format("[{}, {}]", human(i->low), human(i->high)) : std::string("NA");
  };
  for (const FitResult& f : r.fits) {
    rows.push_back(
        {f.group, interval(f.fit.muCi), interval(f.fit.sigmaCi), interval(f.fit.thresholdCi)});
  }
  return rows;
}

std::string fitHeading(const FitReport& r) {
  const auto& o = r.request.options;
  std::string line = fmt::format(
      "psychometric fit ({}): {} ~ {}, {} row{} from {} file{}; guess {}, lapse {}, "
      "threshold at {} correct",
      r.request.functionName, r.request.correct, r.request.level, r.rows, r.rows == 1 ? "" : "s",
      r.files.size(), r.files.size() == 1 ? "" : "s", o.guessFree ? "free" : human(o.guess),
      o.lapseFree ? fmt::format("free in [0, {}]", human(o.lapseMax)) : human(o.lapse),
      human(o.thresholdProportion));
  if (r.request.total) {
    line += fmt::format("; counts of {} trials per row", *r.request.total);
  }
  if (r.request.by) {
    line += fmt::format("; groups by {}", *r.request.by);
  }
  if (!r.filters.empty()) {
    line += fmt::format("; where {}", filterText(r.filters));
  }
  return line;
}

std::string fitNotes(const FitReport& r) {
  std::string out;
  for (const FitResult& f : r.fits) {
    if (!f.fit.note.empty()) {
      out += fmt::format("{}: {}\n", f.group, f.fit.note);
    }
  }
  return out;
}

std::string fitMissingLine(const FitReport& r) {
  return fmt::format("Excluded for missing values (empty or NA): {} row{}", r.excludedMissing,
                     r.excludedMissing == 1 ? "" : "s");
}

std::string fitText(const FitReport& r, bool markdown) {
  auto table = [&](const auto& rows) { return markdown ? markdownTable(rows) : textTable(rows); };
  std::string out = fmt::format("{}\n\n{}", fitHeading(r), table(fitRows(r)));
  if (r.request.options.bootstrapSamples > 0) {
    out += fmt::format("\nParametric bootstrap, {} samples, seed {}:\n",
                       r.request.options.bootstrapSamples, r.request.options.bootstrapSeed);
    out += table(fitCiRows(r));
  }
  if (const std::string notes = fitNotes(r); !notes.empty()) {
    out += fmt::format("\n{}", notes);
  }
  out += fmt::format("\n{}\n", fitMissingLine(r));
  return out;
}

std::string fitCsv(const FitReport& r) {
  std::string out =
      csvLine({"group", "n", "mu", "sigma", "guess", "lapse", "threshold", "slope", "loglik",
               "deviance", "converged", "mu_ci_low", "mu_ci_high", "sigma_ci_low", "sigma_ci_high",
               "threshold_ci_low", "threshold_ci_high"});
  auto low = [](const std::optional<analysis::Interval>& i) {
    return i ? exactCsv(i->low) : std::string();
  };
  auto high = [](const std::optional<analysis::Interval>& i) {
    return i ? exactCsv(i->high) : std::string();
  };
  for (const FitResult& f : r.fits) {
    const analysis::PsychometricFit& p = f.fit;
    out += csvLine({f.group, std::to_string(p.trials), exactCsv(p.mu), exactCsv(p.sigma),
                    exactCsv(p.guess), exactCsv(p.lapse), exactCsv(p.threshold),
                    exactCsv(p.slopeAtThreshold), exactCsv(p.logLikelihood), exactCsv(p.deviance),
                    p.converged ? "true" : "false", low(p.muCi), high(p.muCi), low(p.sigmaCi),
                    high(p.sigmaCi), low(p.thresholdCi), high(p.thresholdCi)});
  }
  return out;
}

std::string intervalJson(const std::optional<analysis::Interval>& i) {
  return i ? fmt::format("[{}, {}]", exactJson(i->low), exactJson(i->high)) : "null";
}

std::string fitJson(const FitReport& r) {
  const auto& o = r.request.options;
  std::string out = "{\n";
  out += fmt::format("  \"level\": {},\n  \"correct\": {},\n  \"total\": {},\n  \"by\": {},\n"
                     "  \"function\": {},\n  \"files\": {},\n",
                     jsonString(r.request.level), jsonString(r.request.correct),
                     r.request.total ? jsonString(*r.request.total) : "null",
                     r.request.by ? jsonString(*r.request.by) : "null",
                     jsonString(r.request.functionName), jsonStringArray(r.files));
  out += fmt::format(
      "  \"guess_free\": {},\n  \"lapse_free\": {},\n  \"lapse_max\": {},\n"
      "  \"threshold_proportion\": {},\n  \"bootstrap\": {},\n  \"seed\": {},\n"
      "  \"ci_level\": {},\n",
      o.guessFree, o.lapseFree, o.lapseFree ? exactJson(o.lapseMax) : std::string("null"),
      exactJson(o.thresholdProportion), o.bootstrapSamples, o.bootstrapSeed, exactJson(o.ciLevel));
  out += fmt::format("  \"rows\": {},\n  \"excluded_missing\": {},\n  \"fits\": [\n", r.rows,
                     r.excludedMissing);
  for (std::size_t i = 0; i < r.fits.size(); ++i) {
    const analysis::PsychometricFit& p = r.fits[i].fit;
    out += fmt::format("    {{\"group\": {}, \"n\": {}, \"mu\": {}, \"sigma\": {}, \"guess\": {}, "
                       "\"lapse\": {}, \"threshold\": {}, \"slope\": {}, \"loglik\": {}, "
                       "\"deviance\": {}, \"converged\": {}, \"note\": {}, \"ci\": {{\"mu\": {}, "
                       "\"sigma\": {}, \"threshold\": {}}}}}{}\n",
                       jsonString(r.fits[i].group), p.trials, exactJson(p.mu), exactJson(p.sigma),
                       exactJson(p.guess), exactJson(p.lapse), exactJson(p.threshold),
                       exactJson(p.slopeAtThreshold), exactJson(p.logLikelihood),
                       exactJson(p.deviance), p.converged, jsonString(p.note), intervalJson(p.muCi),
                       intervalJson(p.sigmaCi), intervalJson(p.thresholdCi),
                       i + 1 < r.fits.size() ? "," : "");
  }
  out += "  ]\n}\n";
  return out;
}

// ---- the command -----------------------------------------------------------------------------

// The one rule for analyze's messages: a message about a place in an input file starts with
// that file ("a.csv:4: ...", "a.csv: cannot open: ...") and is printed as it is; every other
// message gets the command's prefix, "depthcue analyze: ", like usage errors.
template <typename Work>
auto withCommandPrefix(const std::vector<std::string>& files, Work&& work) -> decltype(work()) {
  auto prefixed = [&](const Error& e) {
    const std::string message = e.what();
    for (const std::string& file : files) {
      if (message.starts_with(file + ":")) {
        return message;
      }
    }
    return "depthcue analyze: " + message;
  };
  try {
    return work();
  } catch (const UsageError& e) {
    throw UsageError(prefixed(e));
  } catch (const IoError& e) {
    throw IoError(prefixed(e));
  } catch (const InputError& e) {
    throw InputError(prefixed(e));
  } catch (const DomainError& e) {
    throw DomainError(prefixed(e));
  }
}

int runAnalyze(Args& args, Streams& io) {
  const Format format = parseFormat(args);
  const std::vector<results::RowFilter> filters = parseFilters(args);
  const std::optional<std::string> fit = args.option("fit");
  if (fit) {
    if (*fit != "psychometric") {
      args.fail(fmt::format("--fit {}: expected psychometric", quotedText(*fit)));
    }
    const FitRequest request = parseFitRequest(args);
    const std::vector<std::string> files = args.positionals();
    args.finish();
    if (files.empty()) {
      args.fail("missing result FILE (one or more CSV files)");
    }
    const FitReport report = withCommandPrefix(
        files, [&] { return fitGroups(results::poolCsvFiles(files), request, filters); });
    switch (format) {
    case Format::Text:
      io.out << fitText(report, false);
      break;
    case Format::Markdown:
      io.out << fitText(report, true);
      break;
    case Format::Csv:
      io.out << fitCsv(report);
      break;
    case Format::Json:
      io.out << fitJson(report);
      break;
    }
    return 0;
  }

  const TestChoice choice = parseTest(args);
  const auto dv = args.option("dv");
  const auto factor = args.option("factor");
  const std::vector<std::string> files = args.positionals();
  args.finish();
  if (!dv) {
    args.fail("missing --dv COLUMN (the dependent variable)");
  }
  if (!factor) {
    args.fail("missing --factor COLUMN (the column whose values form the groups)");
  }
  if (files.empty()) {
    args.fail("missing result FILE (one or more CSV files)");
  }
  const OneWayReport report = withCommandPrefix(
      files, [&] { return oneWay(results::poolCsvFiles(files), *dv, *factor, filters, choice); });
  switch (format) {
  case Format::Text:
    io.out << oneWayText(report);
    break;
  case Format::Markdown:
    io.out << oneWayMarkdown(report);
    break;
  case Format::Csv:
    io.out << oneWayCsv(report);
    break;
  case Format::Json:
    io.out << oneWayJson(report);
    break;
  }
  return 0;
}

} // namespace

const Command& analyzeCommand() {
  static const Command command{
      "analyze", "pool result CSV files and run a one-way ANOVA or a psychometric fit",
      "usage: depthcue analyze FILE... --dv COLUMN --factor COLUMN [--where COLUMN=VALUE ...]\n"
      "                        [--test anova|welch|levene|brown-forsythe|all]\n"
      "                        [--format text|json|csv|markdown]\n"
      "       depthcue analyze FILE... --fit psychometric --level COLUMN --correct COLUMN\n"
      "                        [--by COLUMN] [--function gauss|logistic|weibull]\n"
      "                        [--total COLUMN] [--guess G|free] [--lapse L|free]\n"
      "                        [--lapse-max L] [--bootstrap N] [--seed S]\n"
      "                        [--threshold P] [--where COLUMN=VALUE ...] [--format ...]\n\n"
      "Pools the rows of every FILE (their headers must hold the same columns) and keeps those\n"
      "matching every --where. The first form groups the --dv values by the --factor column\n"
      "and prints group descriptives and the one-way ANOVA table; --test adds Welch's ANOVA,\n"
      "Levene's or the Brown-Forsythe test (all: every one). The second form fits\n"
      "psi(x) = guess + (1 - guess - lapse) F(x) by maximum likelihood to trial rows (level,\n"
      "0/1 correct) or, with --total, to count rows (level, correct trials, trials), one fit\n"
      "per --by group; defaults: gauss, guess 0.5, lapse 0 (free: in [0, --lapse-max], 0.1\n"
      "unless given), threshold 0.75, no bootstrap, seed 1. A group whose fitted free\n"
      "asymptotes exclude the threshold proportion reports it as NA. Empty cells and NA are\n"
      "missing: excluded and counted, never read as 0. Messages about a place in a FILE start\n"
      "with it; the others with 'depthcue analyze:'. JSON keys: docs/analyze-json.md.\n",
      runAnalyze};
  return command;
}

} // namespace depthcue::app
