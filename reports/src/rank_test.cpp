#include "depthcue/reports/rank_test.hpp"

#include "depthcue/results/csv_field.hpp"
#include "depthcue/results/row_selection.hpp"
#include "level_cells.hpp"

#include <cstdint>
#include <fmt/format.h>

namespace depthcue::reports {

namespace {

constexpr RankTestKind kKinds[] = {RankTestKind::RankSum, RankTestKind::SignedRank,
                                   RankTestKind::KruskalWallis, RankTestKind::Friedman};

std::string title(RankTestKind kind) {
  switch (kind) {
  case RankTestKind::RankSum:
    return "Wilcoxon rank-sum test (Mann-Whitney)";
  case RankTestKind::SignedRank:
    return "Wilcoxon signed-rank test";
  case RankTestKind::KruskalWallis:
    return "Kruskal-Wallis test";
  case RankTestKind::Friedman:
    return "Friedman test";
  }
  return "rank test";
}

const char* statisticName(RankTestKind kind) {
  switch (kind) {
  case RankTestKind::RankSum:
    return "W";
  case RankTestKind::SignedRank:
    return "V";
  case RankTestKind::KruskalWallis:
  case RankTestKind::Friedman:
    return "chi-squared";
  }
  return "statistic";
}

std::string method(const RankTestReport& r) {
  if (r.result.df > 0.0) {
    return r.result.ties ? "chi-squared, corrected for ties" : "chi-squared";
  }
  if (r.result.exact) {
    return "exact";
  }
  return r.result.ties ? "normal approximation with continuity correction: ties or zero "
                         "differences rule out the exact p"
                       : "normal approximation with continuity correction: 50 or more values";
}

} // namespace

std::optional<RankTestKind> rankTestKindNamed(std::string_view name) {
  for (const RankTestKind k : kKinds) {
    if (rankTestKindName(k) == name) {
      return k;
    }
  }
  return std::nullopt;
}

std::string_view rankTestKindName(RankTestKind kind) {
  switch (kind) {
  case RankTestKind::RankSum:
    return "rank-sum";
  case RankTestKind::SignedRank:
    return "signed-rank";
  case RankTestKind::KruskalWallis:
    return "kruskal-wallis";
  case RankTestKind::Friedman:
    return "friedman";
  }
  return "rank-sum";
}

bool withinSubjects(RankTestKind kind) {
  return kind == RankTestKind::SignedRank || kind == RankTestKind::Friedman;
}

RankTestReport rankTestReport(const results::Table& table, const RankTestRequest& request,
                              const std::vector<results::RowFilter>& filters) {
  RankTestReport report;
  report.request = request;
  const std::size_t dv = table.columnIndex(request.dv);
  const std::vector<std::size_t> rows = selectRows(table, filters, report.source);
  const bool two =
      request.kind == RankTestKind::RankSum || request.kind == RankTestKind::SignedRank;
  const std::string test = "the " + title(request.kind);
  const std::vector<results::RowGroup> levels = detail::factorLevels(
      table, rows, request.factor, 2, two ? 2 : SIZE_MAX, test, report.excludedMissing);
  for (const results::RowGroup& g : levels) {
    report.levels.push_back(g.level);
  }
  if (!withinSubjects(request.kind)) {
    std::vector<std::vector<double>> groups;
    for (const results::RowGroup& g : levels) {
      results::NumericColumn values = results::numericColumn(table, g.rows, dv);
      report.excludedMissing += values.missing;
      groups.push_back(std::move(values.values));
    }
    report.result = request.kind == RankTestKind::RankSum
                        ? analysis::wilcoxonRankSum(groups[0], groups[1])
                        : analysis::kruskalWallis(groups);
    return report;
  }
  const detail::SubjectCells cells = detail::subjectCells(
      table, levels, request.dv, request.factor, *request.subject, test, report.excludedMissing);
  report.aggregatedRows =
      cells.rowsUsed > levels.size() * cells.subjects.size() ? cells.rowsUsed : 0;
  report.subjects = cells.subjects.size();
  if (request.kind == RankTestKind::Friedman) {
    report.result = analysis::friedman(cells.means);
  } else {
    std::vector<double> a, b;
    for (const std::vector<double>& m : cells.means) {
      a.push_back(m[0]);
      b.push_back(m[1]);
    }
    report.result = analysis::wilcoxonSignedRank(a, b);
  }
  return report;
}

Json toJson(const RankTestReport& r) {
  const Json where = whereJson(r.source.filters);
  return Json{{"test", rankTestKindName(r.request.kind)},
              {"dv", r.request.dv},
              {"factor", r.request.factor},
              {"levels", r.levels},
              {"subject", r.request.subject ? Json(*r.request.subject) : Json(nullptr)},
              {"files", r.source.files},
              {"where", where},
              {"rows", r.source.rows},
              {"excluded_missing", r.excludedMissing},
              {"aggregated_rows", r.aggregatedRows},
              {"n", r.result.n},
              {"statistic_name", statisticName(r.request.kind)},
              {"statistic", r.result.statistic},
              {"df", r.result.df > 0.0 ? Json(r.result.df) : Json(nullptr)},
              {"p", r.result.p},
              {"exact", r.result.exact},
              {"ties", r.result.ties},
              {"method", method(r)}};
}

std::string render(const RankTestReport& r, Format format) {
  if (format == Format::Json) {
    return jsonText(toJson(r), {});
  }
  const analysis::RankTest& t = r.result;
  if (format == Format::Csv) {
    return results::csvRecord(std::vector<std::string>{"test", "n", "statistic_name", "statistic",
                                                       "df", "p", "exact", "ties"}) +
           results::csvRecord(
               std::vector<std::string>{std::string(rankTestKindName(r.request.kind)),
                                        std::to_string(t.n), statisticName(r.request.kind),
                                        exactCsv(t.statistic), t.df > 0.0 ? exactCsv(t.df) : "",
                                        exactCsv(t.p), t.exact ? "1" : "0", t.ties ? "1" : "0"});
  }
  std::string levels;
  for (const std::string& l : r.levels) {
    levels += (levels.empty() ? "" : ", ") + l;
  }
  std::string out = fmt::format(
      "{}: {} by {} ({}){}: {}\n", title(r.request.kind), r.request.dv, r.request.factor, levels,
      r.request.subject ? " within " + *r.request.subject : "", rowsFromFiles(r.source));
  if (r.aggregatedRows > 0) {
    out += fmt::format("({} rows averaged to one value per subject and level: {} subjects)\n",
                       r.aggregatedRows, r.subjects);
  }
  const std::string df = t.df > 0.0 ? fmt::format(", df = {}", human(t.df)) : "";
  out += fmt::format("\n{} = {}{}, p = {} ({})\n", statisticName(r.request.kind),
                     human(t.statistic), df, humanP(t.p), method(r));
  out += fmt::format("\n{}\n", excludedLine(r.excludedMissing));
  return out;
}

} // namespace depthcue::reports
