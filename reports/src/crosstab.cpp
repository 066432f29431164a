#include "depthcue/reports/crosstab.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/core/quoted_text.hpp"
#include "depthcue/results/csv_field.hpp"
#include "level_cells.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <map>
#include <set>

namespace depthcue::reports {

namespace {

std::string chiTitle(const CrosstabReport& r) {
  return r.chiSquare.yates ? "Pearson's chi-squared test with Yates's continuity correction"
                           : "Pearson's chi-squared test";
}

std::string apaLine(const CrosstabReport& r) {
  double n = 0.0;
  for (const auto& row : r.counts) {
    for (const std::size_t x : row) {
      n += static_cast<double>(x);
    }
  }
  return fmt::format("chi^2({}, N = {}) = {:.2f}, {}", human(r.chiSquare.df), human(n),
                     r.chiSquare.statistic, apaP(r.chiSquare.p));
}

Rows countRows(const CrosstabReport& r) {
  Rows rows;
  std::vector<std::string> header = {r.request.rows + " \\ " + r.request.columns};
  header.insert(header.end(), r.columnLevels.begin(), r.columnLevels.end());
  header.push_back("total");
  rows.push_back(header);
  std::vector<std::size_t> columnTotals(r.columnLevels.size(), 0);
  std::size_t total = 0;
  for (std::size_t i = 0; i < r.rowLevels.size(); ++i) {
    std::vector<std::string> row = {r.rowLevels[i]};
    std::size_t rowTotal = 0;
    for (std::size_t j = 0; j < r.columnLevels.size(); ++j) {
      row.push_back(std::to_string(r.counts[i][j]));
      rowTotal += r.counts[i][j];
      columnTotals[j] += r.counts[i][j];
    }
    row.push_back(std::to_string(rowTotal));
    total += rowTotal;
    rows.push_back(std::move(row));
  }
  std::vector<std::string> last = {"total"};
  for (const std::size_t t : columnTotals) {
    last.push_back(std::to_string(t));
  }
  last.push_back(std::to_string(total));
  rows.push_back(std::move(last));
  return rows;
}

std::vector<std::string> resultLines(const CrosstabReport& r) {
  std::vector<std::string> lines;
  const analysis::ChiSquareTest& c = r.chiSquare;
  lines.push_back(fmt::format("{}: X-squared = {}, df = {}, p = {}", chiTitle(r),
                              human(c.statistic), human(c.df), humanP(c.p)));
  if (c.smallestExpected < 5.0) {
    lines.push_back(fmt::format("smallest expected count {}: below 5 the chi-squared "
                                "approximation may be poor (Fisher's test is exact)",
                                human(c.smallestExpected)));
  }
  if (const auto& f = r.fisher) {
    std::string line = fmt::format("Fisher's exact test: p = {}", humanP(f->p));
    if (f->oddsRatio) {
      line +=
          fmt::format(", odds ratio {} (conditional MLE), {:g}% CI [{}, {}]", human(*f->oddsRatio),
                      100.0 * f->confidence, human(*f->ciLow), human(*f->ciHigh));
    }
    lines.push_back(line);
  } else {
    lines.push_back(fmt::format("Fisher's exact test: not computed: {}", r.fisherNote));
  }
  if (const auto& p = r.proportions) {
    lines.push_back(fmt::format(
        "proportion of {} = {}: {} {}, {} {}; difference {}, {:g}% CI [{}, {}] (prop.test{})",
        r.request.columns, r.columnLevels.back(), r.rowLevels[0], human(p->p1), r.rowLevels[1],
        human(p->p2), human(p->p1 - p->p2), 100.0 * p->confidence, human(p->ciLow),
        human(p->ciHigh), p->yates ? ", continuity-corrected" : ""));
  }
  lines.push_back("APA: " + apaLine(r));
  return lines;
}

std::string sourceLine(const CrosstabReport& r) {
  if (r.tabulated) {
    std::size_t n = 0;
    for (const auto& row : r.counts) {
      for (const std::size_t x : row) {
        n += x;
      }
    }
    return fmt::format("Counts as given: a {} x {} table of {}", r.counts.size(),
                       r.counts.front().size(), counted(n, "count"));
  }
  std::string line = fmt::format("Counts of {} (rows) by {} (columns): {}", r.request.rows,
                                 r.request.columns, rowsFromFiles(r.source));
  if (!r.source.filters.empty()) {
    line += fmt::format(" where {}", filterText(r.source.filters));
  }
  return line;
}

} // namespace

namespace {
// Chi-squared, Fisher and, for 2 x 2, the proportions, on report.counts.
void runTests(CrosstabReport& report);
} // namespace

CrosstabReport crosstabReport(const results::Table& table, const CrosstabRequest& request,
                              const std::vector<results::RowFilter>& filters) {
  CrosstabReport report;
  report.request = request;
  const std::size_t rowColumn = table.columnIndex(request.rows);
  const std::size_t columnColumn = table.columnIndex(request.columns);
  const std::vector<std::size_t> rows = selectRows(table, filters, report.source);
  std::map<std::pair<std::string, std::string>, std::size_t> cells;
  std::set<std::string> rowLevels, columnLevels;
  for (const std::size_t row : rows) {
    const std::string_view a = table.cell(row, rowColumn);
    const std::string_view b = table.cell(row, columnColumn);
    if (results::isMissing(a) || results::isMissing(b)) {
      ++report.excludedMissing;
      continue;
    }
    ++cells[{std::string(a), std::string(b)}];
    rowLevels.emplace(a);
    columnLevels.emplace(b);
  }
  report.rowLevels = detail::orderedLevels(rowLevels);
  report.columnLevels = detail::orderedLevels(columnLevels);
  for (const auto& [name, levels] : {std::pair<const std::string&, const std::vector<std::string>&>{
                                         request.rows, report.rowLevels},
                                     {request.columns, report.columnLevels}}) {
    if (levels.size() < 2) {
      throw InputError(fmt::format(
          "--crosstab: {} has {} in the selected rows{}; a table of counts needs at least two",
          quotedText(name), counted(levels.size(), "level"),
          levels.size() == 1 ? " (" + quotedShortText(levels.front()) + ")" : ""));
    }
  }
  for (const std::string& a : report.rowLevels) {
    std::vector<std::size_t> counts;
    for (const std::string& b : report.columnLevels) {
      const auto found = cells.find({a, b});
      counts.push_back(found == cells.end() ? 0 : found->second);
    }
    report.counts.push_back(std::move(counts));
  }
  runTests(report);
  return report;
}

namespace {

void runTests(CrosstabReport& report) {
  const CrosstabRequest& request = report.request;
  report.chiSquare = analysis::chiSquareIndependence(report.counts, request.yates);
  try {
    report.fisher = analysis::fisherExact(report.counts);
  } catch (const DomainError& e) {
    report.fisherNote = e.what();
  }
  if (report.counts.size() == 2 && report.counts.front().size() == 2) {
    const auto& c = report.counts;
    report.proportions = analysis::twoProportionTest(c[0][1], c[0][0] + c[0][1], c[1][1],
                                                     c[1][0] + c[1][1], request.yates);
  }
}

} // namespace

CrosstabReport crosstabFromCounts(const analysis::CountTable& counts,
                                  std::vector<std::string> rowLevels,
                                  std::vector<std::string> columnLevels, bool yates) {
  if (counts.size() < 2 || counts.front().size() < 2) {
    throw DomainError("a table of counts needs at least two rows and two columns");
  }
  for (const auto& row : counts) {
    if (row.size() != counts.front().size()) {
      throw DomainError(fmt::format("the table's rows have {} and {} counts; every row needs "
                                    "one per column",
                                    counts.front().size(), row.size()));
    }
  }
  if (rowLevels.size() != counts.size() || columnLevels.size() != counts.front().size()) {
    throw DomainError(fmt::format("{} row and {} column names for a {} x {} table",
                                  rowLevels.size(), columnLevels.size(), counts.size(),
                                  counts.front().size()));
  }
  CrosstabReport report;
  report.request = CrosstabRequest{"rows", "columns", yates};
  report.tabulated = true;
  report.rowLevels = std::move(rowLevels);
  report.columnLevels = std::move(columnLevels);
  report.counts = counts;
  runTests(report);
  return report;
}

Json toJson(const CrosstabReport& r) {
  const analysis::ChiSquareTest& c = r.chiSquare;
  Json fisher = nullptr;
  if (const auto& f = r.fisher) {
    fisher = Json{{"p", f->p},
                  {"odds_ratio", orNull(f->oddsRatio)},
                  {"ci_low", orNull(f->ciLow)},
                  {"ci_high", orNull(f->ciHigh)},
                  {"confidence", f->confidence}};
  }
  Json proportions = nullptr;
  if (const auto& p = r.proportions) {
    proportions = Json{{"level", r.columnLevels.back()},
                       {"p1", p->p1},
                       {"p2", p->p2},
                       {"difference", p->p1 - p->p2},
                       {"ci_low", p->ciLow},
                       {"ci_high", p->ciHigh},
                       {"confidence", p->confidence},
                       {"continuity_correction", p->yates}};
  }
  return Json{{"row_factor", r.request.rows},
              {"column_factor", r.request.columns},
              {"files", r.source.files},
              {"where", whereJson(r.source.filters)},
              {"rows", r.source.rows},
              {"excluded_missing", r.excludedMissing},
              {"row_levels", r.rowLevels},
              {"column_levels", r.columnLevels},
              {"counts", r.counts},
              {"chi_squared", Json{{"statistic", c.statistic},
                                   {"df", c.df},
                                   {"p", c.p},
                                   {"yates", c.yates},
                                   {"smallest_expected", c.smallestExpected},
                                   {"expected", c.expected}}},
              {"fisher", fisher},
              {"fisher_note", r.fisherNote.empty() ? Json(nullptr) : Json(r.fisherNote)},
              {"proportions", proportions},
              {"apa", apaLine(r)}};
}

std::string render(const CrosstabReport& r, Format format) {
  switch (format) {
  case Format::Json:
    return jsonText(toJson(r), {"counts"});
  case Format::Csv: {
    std::string out = results::csvRecord(std::vector<std::string>{"section", "row", "column",
                                                                  "count", "statistic", "df", "p",
                                                                  "estimate", "ci_low", "ci_high"});
    for (std::size_t i = 0; i < r.rowLevels.size(); ++i) {
      for (std::size_t j = 0; j < r.columnLevels.size(); ++j) {
        out += results::csvRecord(
            std::vector<std::string>{"count", r.rowLevels[i], r.columnLevels[j],
                                     std::to_string(r.counts[i][j]), "", "", "", "", "", ""});
      }
    }
    const analysis::ChiSquareTest& c = r.chiSquare;
    out += results::csvRecord(std::vector<std::string>{"chi_squared", "", "", "",
                                                       exactCsv(c.statistic), exactCsv(c.df),
                                                       exactCsv(c.p), "", "", ""});
    if (const auto& f = r.fisher) {
      out += results::csvRecord(std::vector<std::string>{"fisher", "", "", "", "", "",
                                                         exactCsv(f->p), exactCsv(f->oddsRatio),
                                                         exactCsv(f->ciLow), exactCsv(f->ciHigh)});
    }
    if (const auto& p = r.proportions) {
      out += results::csvRecord(std::vector<std::string>{
          "proportion_difference", r.rowLevels[0] + " - " + r.rowLevels[1], r.columnLevels.back(),
          "", "", "", "", exactCsv(p->p1 - p->p2), exactCsv(p->ciLow), exactCsv(p->ciHigh)});
    }
    return out;
  }
  case Format::Markdown: {
    std::string out =
        fmt::format("**{}**\n\n{}\n", markdownCell(sourceLine(r)), markdownTable(countRows(r)));
    for (const std::string& line : resultLines(r)) {
      out += fmt::format("{}\n\n", markdownCell(line));
    }
    if (!r.tabulated) {
      out += fmt::format("{}\n", excludedLine(r.excludedMissing));
    }
    return out;
  }
  case Format::Text:
    break;
  }
  std::string out = fmt::format("{}\n\n{}\n", sourceLine(r), textTable(countRows(r)));
  for (const std::string& line : resultLines(r)) {
    out += line + "\n";
  }
  if (!r.tabulated) {
    out += fmt::format("\n{}\n", excludedLine(r.excludedMissing));
  }
  return out;
}

} // namespace depthcue::reports
