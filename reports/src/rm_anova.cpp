#include "depthcue/reports/rm_anova.hpp"

#include "depthcue/results/csv_field.hpp"
#include "level_cells.hpp"

#include <cstdint>
#include <fmt/format.h>

namespace depthcue::reports {

namespace {} // namespace

RmAnovaReport rmAnovaReport(const results::Table& table, const RmAnovaRequest& request,
                            const std::vector<results::RowFilter>& filters) {
  RmAnovaReport report;
  report.request = request;
  table.columnIndex(request.dv); // unknown columns are reported before anything else
  const std::vector<std::size_t> rows = selectRows(table, filters, report.source);
  const std::vector<results::RowGroup> levels =
      detail::factorLevels(table, rows, request.within, 2, SIZE_MAX, "a repeated-measures ANOVA",
                           report.excludedMissing);
  for (const results::RowGroup& g : levels) {
    report.levels.push_back(g.level);
  }
  const detail::SubjectCells cells =
      detail::subjectCells(table, levels, request.dv, request.within, request.subject,
                           "a repeated-measures ANOVA", report.excludedMissing);
  report.aggregatedRows =
      cells.rowsUsed > levels.size() * cells.subjects.size() ? cells.rowsUsed : 0;
  report.anova = analysis::rmAnova(cells.means);
  return report;
}

std::string apaLine(const RmAnovaReport& r) {
  const analysis::RmAnova& a = r.anova;
  return fmt::format("F({}, {}) = {:.2f}, {}, generalized eta^2 = {}", human(a.df1), human(a.df2),
                     a.f, apaP(a.p), apaNumber(a.generalizedEta2, 2));
}

Json toJson(const RmAnovaReport& r) {
  const analysis::RmAnova& a = r.anova;
  const auto orNullOpt = [](const std::optional<double>& x) { return orNull(x); };
  return Json{{"dv", r.request.dv},
              {"within", r.request.within},
              {"subject", r.request.subject},
              {"levels", r.levels},
              {"files", r.source.files},
              {"where", whereJson(r.source.filters)},
              {"rows", r.source.rows},
              {"excluded_missing", r.excludedMissing},
              {"aggregated_rows", r.aggregatedRows},
              {"subjects", a.subjects},
              {"ss_condition", a.ssCondition},
              {"ss_subjects", a.ssSubjects},
              {"ss_error", a.ssError},
              {"df1", a.df1},
              {"df2", a.df2},
              {"f", a.f},
              {"p", a.p},
              {"partial_eta2", a.partialEta2},
              {"generalized_eta2", a.generalizedEta2},
              {"mauchly_w", orNullOpt(a.mauchlyW)},
              {"mauchly_p", orNullOpt(a.mauchlyP)},
              {"gg_epsilon", orNullOpt(a.ggEpsilon)},
              {"gg_p", orNullOpt(a.ggP)},
              {"hf_epsilon", orNullOpt(a.hfEpsilon)},
              {"hf_p", orNullOpt(a.hfP)},
              {"apa", apaLine(r)}};
}

std::string render(const RmAnovaReport& r, Format format) {
  const analysis::RmAnova& a = r.anova;
  if (format == Format::Json) {
    return jsonText(toJson(r), {});
  }
  if (format == Format::Csv) {
    return results::csvRecord(std::vector<std::string>{"term", "df", "sum_sq", "mean_sq", "f", "p",
                                                       "gg_epsilon", "gg_p", "hf_epsilon", "hf_p",
                                                       "generalized_eta2"}) +
           results::csvRecord(std::vector<std::string>{
               r.request.within, exactCsv(a.df1), exactCsv(a.ssCondition),
               exactCsv(a.ssCondition / a.df1), exactCsv(a.f), exactCsv(a.p), exactCsv(a.ggEpsilon),
               exactCsv(a.ggP), exactCsv(a.hfEpsilon), exactCsv(a.hfP),
               exactCsv(a.generalizedEta2)}) +
           results::csvRecord(
               std::vector<std::string>{"Residuals", exactCsv(a.df2), exactCsv(a.ssError),
                                        exactCsv(a.ssError / a.df2), "", "", "", "", "", "", ""}) +
           results::csvRecord(
               std::vector<std::string>{"subjects", exactCsv(static_cast<double>(a.subjects) - 1.0),
                                        exactCsv(a.ssSubjects), "", "", "", "", "", "", "", ""});
  }
  const Rows table = {
      {"", "Df", "Sum Sq", "Mean Sq", "F value", "Pr(>F)"},
      {r.request.within, human(a.df1), human(a.ssCondition), human(a.ssCondition / a.df1),
       human(a.f), humanP(a.p)},
      {"Residuals", human(a.df2), human(a.ssError), human(a.ssError / a.df2), "", ""}};
  std::string out = fmt::format(
      "Repeated-measures ANOVA: {} ~ {} within {}: {} subjects at {} levels, {}\n", r.request.dv,
      r.request.within, r.request.subject, a.subjects, a.levels, rowsFromFiles(r.source));
  if (r.aggregatedRows > 0) {
    out += fmt::format("({} rows averaged to one value per subject and level)\n", r.aggregatedRows);
  }
  out += '\n';
  out += format == Format::Markdown ? markdownTable(table) : textTable(table);
  out += fmt::format("Subjects: Sum Sq {} on {} df\n", human(a.ssSubjects), a.subjects - 1);
  if (a.ggEpsilon) {
    out += fmt::format("\nSphericity: Mauchly's W = {}, p = {}\n", human(*a.mauchlyW),
                       a.mauchlyP ? humanP(*a.mauchlyP) : "NA");
    out +=
        fmt::format("Greenhouse-Geisser epsilon {}: p = {}\n", human(*a.ggEpsilon), humanP(*a.ggP));
    if (a.hfEpsilon) {
      out += fmt::format("Huynh-Feldt epsilon {}{}: p = {}\n", human(*a.hfEpsilon),
                         *a.hfEpsilon > 1.0 ? " (above 1: its p uses 1)" : "", humanP(*a.hfP));
    } else {
      out += "Huynh-Feldt epsilon: undefined with two subjects\n";
    }
  } else {
    out += "\nSphericity: two levels, one contrast: nothing to correct\n";
  }
  out += fmt::format("generalized eta^2 = {}, partial eta^2 = {}\n", human(a.generalizedEta2),
                     human(a.partialEta2));
  out += fmt::format("\n{}\n", apaLine(r));
  out += fmt::format("\n{}\n", excludedLine(r.excludedMissing));
  return out;
}

} // namespace depthcue::reports
