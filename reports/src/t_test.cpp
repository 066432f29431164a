#include "depthcue/reports/t_test.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/core/quoted_text.hpp"
#include "depthcue/results/csv_field.hpp"
#include "depthcue/results/row_selection.hpp"
#include "level_cells.hpp"

#include <cmath>
#include <fmt/format.h>

namespace depthcue::reports {

using analysis::TTestKind;

std::optional<TTestKind> tTestKindNamed(std::string_view name) {
  for (const TTestKind k :
       {TTestKind::OneSample, TTestKind::Paired, TTestKind::Student, TTestKind::Welch}) {
    if (tTestKindName(k) == name) {
      return k;
    }
  }
  return std::nullopt;
}

std::string_view tTestKindName(TTestKind kind) {
  switch (kind) {
  case TTestKind::OneSample:
    return "one-sample";
  case TTestKind::Paired:
    return "paired";
  case TTestKind::Student:
    return "student";
  case TTestKind::Welch:
    return "welch";
  }
  return "welch";
}

namespace {

std::string title(TTestKind kind) {
  switch (kind) {
  case TTestKind::OneSample:
    return "One-sample t-test";
  case TTestKind::Paired:
    return "Paired t-test";
  case TTestKind::Student:
    return "Student's t-test (pooled variance)";
  case TTestKind::Welch:
    return "Welch's t-test";
  }
  return "t-test";
}

} // namespace

TTestReport tTestReport(const results::Table& table, const TTestRequest& request,
                        const std::vector<results::RowFilter>& filters) {
  TTestReport report;
  report.request = request;
  const std::size_t dv = table.columnIndex(request.dv);
  const std::vector<std::size_t> rows = selectRows(table, filters, report.source);
  analysis::TTestResult& r = report.result;
  if (request.kind == TTestKind::OneSample) {
    const results::NumericColumn x = results::numericColumn(table, rows, dv);
    report.excludedMissing = x.missing;
    r = analysis::oneSampleTTest(x.values, request.mu, request.confidence);
    return report;
  }
  const std::vector<results::RowGroup> levels =
      detail::factorLevels(table, rows, *request.factor, 2, 2, "a t-test", report.excludedMissing);
  report.levels = {levels[0].level, levels[1].level};
  if (request.kind != TTestKind::Paired) {
    const results::NumericColumn a = results::numericColumn(table, levels[0].rows, dv);
    const results::NumericColumn b = results::numericColumn(table, levels[1].rows, dv);
    report.excludedMissing += a.missing + b.missing;
    r = analysis::twoSampleTTest(a.values, b.values, request.kind == TTestKind::Welch,
                                 request.confidence);
    return report;
  }
  // Paired: each subject's mean at each level, subjects in order of first appearance.
  const detail::SubjectCells cells =
      detail::subjectCells(table, levels, request.dv, *request.factor, *request.subject,
                           "a paired test", report.excludedMissing);
  std::vector<double> a, b;
  for (const std::vector<double>& m : cells.means) {
    a.push_back(m[0]);
    b.push_back(m[1]);
  }
  report.aggregatedRows = cells.rowsUsed > 2 * cells.subjects.size() ? cells.rowsUsed : 0;
  r = analysis::pairedTTest(a, b, request.confidence);
  return report;
}

namespace {

std::string what(const TTestReport& r) {
  const TTestRequest& q = r.request;
  if (q.kind == TTestKind::OneSample) {
    return fmt::format("{} against mu = {:g}", q.dv, q.mu);
  }
  std::string text = fmt::format("{} by {} ({} - {})", q.dv, *q.factor, r.levels[0], r.levels[1]);
  if (q.kind == TTestKind::Paired) {
    text += fmt::format(" within {}", *q.subject);
  }
  return text;
}

} // namespace

std::string apaLine(const TTestReport& r) {
  const analysis::TTestResult& t = r.result;
  std::string line = fmt::format("t({:.4g}) = {:.2f}, {}, d = {:.2f} [{:.2f}, {:.2f}]", t.df, t.t,
                                 apaP(t.p), t.cohenD, t.dCiLow, t.dCiHigh);
  return line;
}

std::string render(const TTestReport& r, Format format) {
  const analysis::TTestResult& t = r.result;
  const double level = r.request.confidence * 100.0;
  if (format == Format::Json) {
    return jsonText(toJson(r), {});
  }
  const Rows table = {
      {"", "estimate", fmt::format("{:g}% CI low", level), fmt::format("{:g}% CI high", level)},
      {r.request.kind == TTestKind::OneSample ? "mean - mu" : "mean difference", human(t.estimate),
       human(t.ciLow), human(t.ciHigh)},
      {r.request.kind == TTestKind::Paired ? "Cohen's d_z" : "Cohen's d", human(t.cohenD),
       human(t.dCiLow), human(t.dCiHigh)},
      {"Hedges' g", std::isnan(t.hedgesG) ? "NA" : human(t.hedgesG),
       std::isnan(t.gCiLow) ? "NA" : human(t.gCiLow),
       std::isnan(t.gCiHigh) ? "NA" : human(t.gCiHigh)}};
  if (format == Format::Csv) {
    std::string out = results::csvRecord(std::vector<std::string>{
        "test", "n1", "n2", "t", "df", "p", "estimate", "ci_low", "ci_high", "cohen_d", "d_ci_low",
        "d_ci_high", "hedges_g", "g_ci_low", "g_ci_high"});
    out += results::csvRecord(std::vector<std::string>{
        std::string(tTestKindName(r.request.kind)), std::to_string(t.n1), std::to_string(t.n2),
        exactCsv(t.t), exactCsv(t.df), exactCsv(t.p), exactCsv(t.estimate), exactCsv(t.ciLow),
        exactCsv(t.ciHigh), exactCsv(t.cohenD), exactCsv(t.dCiLow), exactCsv(t.dCiHigh),
        exactCsv(t.hedgesG), exactCsv(t.gCiLow), exactCsv(t.gCiHigh)});
    return out;
  }
  std::string out =
      fmt::format("{}: {}: {}\n", title(r.request.kind), what(r), rowsFromFiles(r.source));
  if (r.aggregatedRows > 0) {
    out += fmt::format("({} rows averaged to one value per subject and level: {} subjects)\n",
                       r.aggregatedRows, t.n1);
  }
  out += fmt::format("\nt = {}, df = {}, p = {}\n", human(t.t), human(t.df), humanP(t.p));
  out += format == Format::Markdown ? markdownTable(table) : textTable(table);
  out += fmt::format("\n{}\n", apaLine(r));
  out += fmt::format("\n{}\n", excludedLine(r.excludedMissing));
  return out;
}

Json toJson(const TTestReport& r) {
  const analysis::TTestResult& t = r.result;
  const Json where = whereJson(r.source.filters);
  const auto interval = [](double low, double high) { return Json::array({low, high}); };
  return Json{{"test", tTestKindName(r.request.kind)},
              {"dv", r.request.dv},
              {"factor", r.request.factor ? Json(*r.request.factor) : Json(nullptr)},
              {"levels", r.levels},
              {"subject", r.request.subject ? Json(*r.request.subject) : Json(nullptr)},
              {"mu", r.request.kind == TTestKind::OneSample ? Json(r.request.mu) : Json(nullptr)},
              {"files", r.source.files},
              {"where", where},
              {"rows", r.source.rows},
              {"excluded_missing", r.excludedMissing},
              {"aggregated_rows", r.aggregatedRows},
              {"n1", t.n1},
              {"n2", t.n2},
              {"t", t.t},
              {"df", t.df},
              {"p", t.p},
              {"confidence", r.request.confidence},
              {"estimate", t.estimate},
              {"ci", interval(t.ciLow, t.ciHigh)},
              {"cohen_d", t.cohenD},
              {"d_ci", interval(t.dCiLow, t.dCiHigh)},
              {"hedges_g", t.hedgesG},
              {"g_ci", interval(t.gCiLow, t.gCiHigh)},
              {"apa", apaLine(r)}};
}

} // namespace depthcue::reports
