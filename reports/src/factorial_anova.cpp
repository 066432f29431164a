#include "depthcue/reports/factorial_anova.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/core/quoted_text.hpp"
#include "depthcue/results/csv_field.hpp"
#include "depthcue/results/row_selection.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <map>
#include <set>

namespace depthcue::reports {

namespace {

using analysis::FactorialEffect;

// A factor's levels in order of first appearance and each used row's level index.
struct FactorColumn {
  std::string name;
  std::size_t column = 0;
  std::vector<std::string> levels;
  std::map<std::string, std::size_t, std::less<>> index;
};

std::size_t levelOf(FactorColumn& f, std::string_view cell) {
  auto [it, added] = f.index.try_emplace(std::string(cell), f.levels.size());
  if (added) {
    f.levels.emplace_back(cell);
  }
  return it->second;
}

std::string designTitle(const FactorialRequest& r) {
  if (r.within.empty()) {
    return "Between-subjects ANOVA";
  }
  return r.between.empty() ? "Repeated-measures ANOVA" : "Mixed ANOVA";
}

// For messages: "a mixed ANOVA needs ...".
std::string designNoun(const FactorialRequest& r) {
  if (r.within.empty()) {
    return "a between-subjects ANOVA";
  }
  return r.between.empty() ? "a repeated-measures ANOVA" : "a mixed ANOVA";
}

std::string typeName(analysis::SumOfSquaresType type) {
  return type == analysis::SumOfSquaresType::II ? "II" : "III";
}

// "display 'light_field', method 'mip'".
std::string cellText(const std::vector<FactorColumn>& factors,
                     const std::vector<std::size_t>& levels) {
  std::vector<std::string> parts;
  for (std::size_t f = 0; f < factors.size(); ++f) {
    parts.push_back(fmt::format("{} {}", quotedText(factors[f].name),
                                quotedShortText(factors[f].levels[levels[f]])));
  }
  return fmt::format("{}", fmt::join(parts, ", "));
}

// Row-major index of a cell over factors with these level counts, and back.
std::size_t cellIndex(const std::vector<std::size_t>& levels,
                      const std::vector<std::size_t>& counts) {
  std::size_t index = 0;
  for (std::size_t f = 0; f < counts.size(); ++f) {
    index = index * counts[f] + levels[f];
  }
  return index;
}

std::vector<std::size_t> cellLevels(std::size_t index, const std::vector<std::size_t>& counts) {
  std::vector<std::size_t> levels(counts.size());
  for (std::size_t f = counts.size(); f-- > 0;) {
    levels[f] = index % counts[f];
    index /= counts[f];
  }
  return levels;
}

std::vector<std::size_t> levelCounts(const std::vector<FactorColumn>& factors) {
  std::vector<std::size_t> counts;
  for (const FactorColumn& f : factors) {
    counts.push_back(f.levels.size());
  }
  return counts;
}

bool sphericityApplies(const FactorialEffect& e) {
  return e.ggEpsilon.has_value();
}

std::string_view adjustName(analysis::EmmAdjust a) {
  switch (a) {
  case analysis::EmmAdjust::Holm:
    return "holm";
  case analysis::EmmAdjust::Bonferroni:
    return "bonferroni";
  case analysis::EmmAdjust::BenjaminiHochberg:
    return "bh";
  case analysis::EmmAdjust::None:
    return "none";
  case analysis::EmmAdjust::Tukey:
    break;
  }
  return "tukey";
}

const std::vector<std::string>& meansLevels(const FactorialReport& r) {
  const analysis::FactorialMeans& m = *r.means;
  return m.within ? r.withinLevels[m.factor] : r.betweenLevels[m.factor];
}

std::string dfText(double df) {
  return df == std::round(df) ? human(df) : fmt::format("{:.2f}", df);
}

} // namespace

FactorialReport factorialReport(const results::Table& table, const FactorialRequest& request,
                                const std::vector<results::RowFilter>& filters) {
  FactorialReport report;
  report.request = request;
  if (!request.within.empty() && !request.subject) {
    throw InputError("--within needs --subject COLUMN (whose rows are one subject's)");
  }
  const std::size_t dvColumn = table.columnIndex(request.dv);
  std::set<std::string> named;
  const auto factorColumns = [&](const std::vector<std::string>& names, const char* option) {
    std::vector<FactorColumn> out;
    for (const std::string& name : names) {
      if (!named.insert(name).second || name == request.dv || name == request.subject) {
        throw InputError(fmt::format("{} {}: the column is already used as the dependent "
                                     "variable, the subject or another factor",
                                     option, quotedText(name)));
      }
      out.push_back({name, table.columnIndex(name), {}, {}});
    }
    return out;
  };
  std::vector<FactorColumn> between = factorColumns(request.between, "--between");
  std::vector<FactorColumn> within = factorColumns(request.within, "--within");
  // A flag and an index rather than an optional index: GCC 12 warns that the optional's
  // value may be used uninitialized where every use is guarded.
  const bool bySubject = request.subject.has_value();
  const std::size_t subjectColumn = bySubject ? table.columnIndex(*request.subject) : 0;
  const std::vector<std::size_t> rows = selectRows(table, filters, report.source);

  // The rows with every cell present; their levels and values.
  const results::NumericColumn values = results::numericColumn(table, rows, dvColumn);
  report.excludedMissing += values.missing;
  struct UsedRow {
    std::size_t row;
    double value;
    std::vector<std::size_t> between, within;
  };
  std::vector<UsedRow> used;
  for (std::size_t i = 0; i < values.values.size(); ++i) {
    const std::size_t row = values.rows[i];
    bool missing = bySubject && results::isMissing(table.cell(row, subjectColumn));
    for (const auto* factors : {&between, &within}) {
      for (const FactorColumn& f : *factors) {
        missing = missing || results::isMissing(table.cell(row, f.column));
      }
    }
    if (missing) {
      ++report.excludedMissing;
      continue;
    }
    UsedRow u{row, values.values[i], {}, {}};
    for (FactorColumn& f : between) {
      u.between.push_back(levelOf(f, table.cell(row, f.column)));
    }
    for (FactorColumn& f : within) {
      u.within.push_back(levelOf(f, table.cell(row, f.column)));
    }
    used.push_back(std::move(u));
  }
  const std::string test = designNoun(request);
  for (const auto* factors : {&between, &within}) {
    const char* option = factors == &between ? "--between" : "--within";
    for (const FactorColumn& f : *factors) {
      if (f.levels.size() < 2) {
        throw InputError(fmt::format(
            "{} {} has {} level{} in the selected rows{}; a factor needs at least two", option,
            quotedText(f.name), f.levels.size(), f.levels.size() == 1 ? "" : "s",
            f.levels.empty() ? "" : " (" + quotedShortText(f.levels.front()) + ")"));
      }
    }
  }

  // Units: subjects (averaging their rows per within cell) or, without --subject, rows.
  const std::vector<std::size_t> withinCounts = levelCounts(within);
  std::size_t cells = 1;
  for (const std::size_t c : withinCounts) {
    cells *= c;
  }
  std::vector<std::string> unitNames;
  std::vector<std::vector<std::size_t>> unitBetween;
  std::vector<std::vector<std::pair<double, std::size_t>>> sums; // per unit and cell
  std::map<std::string, std::size_t, std::less<>> unitIndex;
  for (const UsedRow& u : used) {
    std::size_t unit = unitNames.size();
    if (bySubject) {
      const std::string_view id = table.cell(u.row, subjectColumn);
      auto [it, added] = unitIndex.try_emplace(std::string(id), unitNames.size());
      unit = it->second;
      if (!added) {
        for (std::size_t f = 0; f < between.size(); ++f) {
          if (unitBetween[unit][f] != u.between[f]) {
            throw InputError(fmt::format(
                "--between {}: subject {} has rows at both {} and {}; a between-subject factor "
                "is constant within a subject (is it a --within factor?)",
                quotedText(between[f].name), quotedShortText(id),
                quotedShortText(between[f].levels[unitBetween[unit][f]]),
                quotedShortText(between[f].levels[u.between[f]])));
          }
        }
      }
    }
    if (unit == unitNames.size()) {
      unitNames.emplace_back(bySubject ? table.cell(u.row, subjectColumn) : "");
      unitBetween.push_back(u.between);
      sums.emplace_back(cells, std::pair<double, std::size_t>{0.0, 0});
    }
    auto& [sum, n] = sums[unit][cellIndex(u.within, withinCounts)];
    sum += u.value;
    ++n;
  }

  analysis::FactorialData data;
  for (std::size_t unit = 0; unit < unitNames.size(); ++unit) {
    std::vector<double> means;
    for (std::size_t c = 0; c < cells; ++c) {
      const auto& [sum, n] = sums[unit][c];
      if (n == 0) {
        throw InputError(fmt::format(
            "--subject {}: subject {} has no value of {} at {}; {} needs every subject in "
            "every within cell (--where can leave the subject out)",
            quotedText(*request.subject), quotedShortText(unitNames[unit]), quotedText(request.dv),
            cellText(within, cellLevels(c, withinCounts)), test));
      }
      means.push_back(sum / static_cast<double>(n));
      report.aggregated = report.aggregated || n > 1;
      report.rowsUsed += n;
    }
    data.between.push_back(unitBetween[unit]);
    data.values.push_back(std::move(means));
  }

  const std::vector<std::size_t> betweenCounts = levelCounts(between);
  std::size_t betweenCells = 1;
  for (const std::size_t c : betweenCounts) {
    betweenCells *= c;
  }
  report.unitsPerBetweenCell.assign(betweenCells, 0);
  for (const auto& levels : data.between) {
    ++report.unitsPerBetweenCell[cellIndex(levels, betweenCounts)];
  }
  for (std::size_t c = 0; c < betweenCells; ++c) {
    if (report.unitsPerBetweenCell[c] == 0) {
      throw InputError(fmt::format("the between cell {} has no {} in the selected rows; {} "
                                   "needs every combination of the --between levels",
                                   cellText(between, cellLevels(c, betweenCounts)),
                                   bySubject ? "subjects" : "rows", test));
    }
  }

  for (const FactorColumn& f : between) {
    report.design.betweenNames.push_back(f.name);
    report.design.betweenLevels.push_back(f.levels.size());
    report.betweenLevels.push_back(f.levels);
  }
  for (const FactorColumn& f : within) {
    report.design.withinNames.push_back(f.name);
    report.design.withinLevels.push_back(f.levels.size());
    report.withinLevels.push_back(f.levels);
  }
  report.anova = analysis::factorialAnova(report.design, data, request.type);
  report.data = data;
  report.unitNames = unitNames;
  if (request.emmeans) {
    const auto at = [&](const std::vector<std::string>& names) {
      return static_cast<std::size_t>(std::find(names.begin(), names.end(), *request.emmeans) -
                                      names.begin());
    };
    const std::size_t b = at(request.between), w = at(request.within);
    if (b == request.between.size() && w == request.within.size()) {
      throw InputError(fmt::format("--emmeans {}: not a --between or --within factor of the "
                                   "design",
                                   quotedText(*request.emmeans)));
    }
    const bool isWithin = w < request.within.size();
    report.means =
        analysis::factorialMeans(report.design, data, isWithin, isWithin ? w : b, request.adjust);
  }
  return report;
}

std::optional<analysis::EmmAdjust> emmAdjustNamed(std::string_view name) {
  using analysis::EmmAdjust;
  if (name == "tukey") {
    return EmmAdjust::Tukey;
  }
  if (name == "holm") {
    return EmmAdjust::Holm;
  }
  if (name == "bonferroni") {
    return EmmAdjust::Bonferroni;
  }
  if (name == "bh") {
    return EmmAdjust::BenjaminiHochberg;
  }
  if (name == "none") {
    return EmmAdjust::None;
  }
  return std::nullopt;
}

std::string apaLine(const FactorialEffect& e) {
  const bool corrected = sphericityApplies(e);
  const double scale = corrected ? *e.ggEpsilon : 1.0;
  std::string line = fmt::format("F({}, {}) = {:.2f}, {}", dfText(scale * e.df1),
                                 dfText(scale * e.df2), e.f, apaP(corrected ? *e.ggP : e.p));
  line += fmt::format(", eta^2_p = {}", apaNumber(e.partialEta2, 2));
  if (e.partialEta2Interval) {
    line += fmt::format(", {:g}% CI [{}, {}]", 100.0 * e.partialEta2Interval->confidence,
                        apaNumber(e.partialEta2Interval->low, 2),
                        apaNumber(e.partialEta2Interval->high, 2));
  }
  line += fmt::format(", eta^2_G = {}", apaNumber(e.generalizedEta2, 2));
  if (corrected) {
    line += " (Greenhouse-Geisser)";
  }
  return line;
}

namespace {

Json meansJson(const FactorialReport& r) {
  if (!r.means) {
    return nullptr;
  }
  const analysis::FactorialMeans& m = *r.means;
  const std::vector<std::string>& names = meansLevels(r);
  Json levels = Json::array();
  for (std::size_t i = 0; i < m.levels.size(); ++i) {
    const auto& l = m.levels[i];
    levels.push_back(Json{{"level", names[i]},
                          {"emmean", l.mean},
                          {"se", l.se},
                          {"df", l.df},
                          {"ci_low", l.ciLow},
                          {"ci_high", l.ciHigh}});
  }
  Json pairs = Json::array();
  for (const analysis::EmmPair& p : m.pairs) {
    pairs.push_back(Json{{"contrast", names[p.first] + " - " + names[p.second]},
                         {"estimate", p.estimate},
                         {"se", p.se},
                         {"df", p.df},
                         {"t", p.t},
                         {"p", p.p},
                         {"p_adjusted", p.pAdjusted}});
  }
  return Json{{"factor", *r.request.emmeans},
              {"within", m.within},
              {"adjust", std::string(adjustName(m.adjust))},
              {"confidence", m.confidence},
              {"levels", levels},
              {"pairs", pairs}};
}

} // namespace

Json toJson(const FactorialReport& r) {
  Json levels = Json::object();
  for (std::size_t f = 0; f < r.betweenLevels.size(); ++f) {
    levels[r.design.betweenNames[f]] = r.betweenLevels[f];
  }
  for (std::size_t f = 0; f < r.withinLevels.size(); ++f) {
    levels[r.design.withinNames[f]] = r.withinLevels[f];
  }
  Json effects = Json::array();
  for (const FactorialEffect& e : r.anova.effects) {
    std::vector<std::string> betweenNames, withinNames;
    for (const std::size_t f : e.between) {
      betweenNames.push_back(r.design.betweenNames[f]);
    }
    for (const std::size_t f : e.within) {
      withinNames.push_back(r.design.withinNames[f]);
    }
    const auto& ci = e.partialEta2Interval;
    effects.push_back(Json{{"effect", analysis::effectName(e, r.design)},
                           {"between", betweenNames},
                           {"within", withinNames},
                           {"df1", e.df1},
                           {"df2", e.df2},
                           {"ss", e.ss},
                           {"ss_error", e.ssError},
                           {"mse", e.ssError / e.df2},
                           {"f", e.f},
                           {"p", e.p},
                           {"ges", e.generalizedEta2},
                           {"pes", e.partialEta2},
                           {"pes_ci_low", ci ? Json(ci->low) : Json(nullptr)},
                           {"pes_ci_high", ci ? Json(ci->high) : Json(nullptr)},
                           {"partial_omega2", orNull(e.partialOmega2)},
                           {"mauchly_w", orNull(e.mauchlyW)},
                           {"mauchly_p", orNull(e.mauchlyP)},
                           {"gg_epsilon", orNull(e.ggEpsilon)},
                           {"gg_p", orNull(e.ggP)},
                           {"hf_epsilon", orNull(e.hfEpsilon)},
                           {"hf_p", orNull(e.hfP)},
                           {"apa", apaLine(e)}});
  }
  return Json{{"dv", r.request.dv},
              {"between", r.request.between},
              {"within", r.request.within},
              {"subject", r.request.subject ? Json(*r.request.subject) : Json(nullptr)},
              {"ss_type", typeName(r.request.type)},
              {"levels", levels},
              {"files", r.source.files},
              {"where", whereJson(r.source.filters)},
              {"rows", r.source.rows},
              {"excluded_missing", r.excludedMissing},
              {"rows_used", r.rowsUsed},
              {"aggregated", r.aggregated},
              {"units", r.anova.units},
              {"units_per_between_cell", r.unitsPerBetweenCell},
              {"residual_df", r.anova.residualDf},
              {"effects", effects},
              {"emmeans", meansJson(r)}};
}

std::string render(const FactorialReport& r, Format format) {
  const analysis::FactorialAnova& a = r.anova;
  if (format == Format::Json) {
    return jsonText(toJson(r), {"effects"});
  }
  if (format == Format::Csv) {
    std::string out = results::csvRecord(std::vector<std::string>{"section",
                                                                  "effect",
                                                                  "df1",
                                                                  "df2",
                                                                  "sum_sq",
                                                                  "error_ss",
                                                                  "f",
                                                                  "p",
                                                                  "ges",
                                                                  "pes",
                                                                  "pes_ci_low",
                                                                  "pes_ci_high",
                                                                  "partial_omega2",
                                                                  "mauchly_w",
                                                                  "mauchly_p",
                                                                  "gg_epsilon",
                                                                  "gg_p",
                                                                  "hf_epsilon",
                                                                  "hf_p",
                                                                  "estimate",
                                                                  "se",
                                                                  "ci_low",
                                                                  "ci_high",
                                                                  "t",
                                                                  "p_adjusted"});
    for (const FactorialEffect& e : a.effects) {
      const auto& ci = e.partialEta2Interval;
      out += results::csvRecord(std::vector<std::string>{"effect",
                                                         analysis::effectName(e, r.design),
                                                         exactCsv(e.df1),
                                                         exactCsv(e.df2),
                                                         exactCsv(e.ss),
                                                         exactCsv(e.ssError),
                                                         exactCsv(e.f),
                                                         exactCsv(e.p),
                                                         exactCsv(e.generalizedEta2),
                                                         exactCsv(e.partialEta2),
                                                         ci ? exactCsv(ci->low) : "",
                                                         ci ? exactCsv(ci->high) : "",
                                                         exactCsv(e.partialOmega2),
                                                         exactCsv(e.mauchlyW),
                                                         exactCsv(e.mauchlyP),
                                                         exactCsv(e.ggEpsilon),
                                                         exactCsv(e.ggP),
                                                         exactCsv(e.hfEpsilon),
                                                         exactCsv(e.hfP),
                                                         "",
                                                         "",
                                                         "",
                                                         "",
                                                         "",
                                                         ""});
    }
    if (r.means) {
      // emmean rows: effect = the level, df2 = df; pair rows: effect = "a - b", p unadjusted.
      const std::vector<std::string>& names = meansLevels(r);
      for (std::size_t i = 0; i < r.means->levels.size(); ++i) {
        const auto& l = r.means->levels[i];
        std::vector<std::string> row(25);
        row[0] = "emmean";
        row[1] = names[i];
        row[3] = exactCsv(l.df);
        row[19] = exactCsv(l.mean);
        row[20] = exactCsv(l.se);
        row[21] = exactCsv(l.ciLow);
        row[22] = exactCsv(l.ciHigh);
        out += results::csvRecord(row);
      }
      for (const analysis::EmmPair& p : r.means->pairs) {
        std::vector<std::string> row(25);
        row[0] = "pair";
        row[1] = names[p.first] + " - " + names[p.second];
        row[3] = exactCsv(p.df);
        row[7] = exactCsv(p.p);
        row[19] = exactCsv(p.estimate);
        row[20] = exactCsv(p.se);
        row[23] = exactCsv(p.t);
        row[24] = exactCsv(p.pAdjusted);
        out += results::csvRecord(row);
      }
    }
    return out;
  }
  const bool markdown = format == Format::Markdown;
  const auto table = [&](const Rows& rows) {
    return markdown ? markdownTable(rows) : textTable(rows);
  };
  const auto line = [&](const std::string& text) {
    return (markdown ? markdownCell(text) : text) + "\n";
  };

  std::vector<std::string> factorParts;
  for (std::size_t f = 0; f < r.betweenLevels.size(); ++f) {
    factorParts.push_back(fmt::format("{} ({} levels, between)", r.design.betweenNames[f],
                                      r.betweenLevels[f].size()));
  }
  for (std::size_t f = 0; f < r.withinLevels.size(); ++f) {
    factorParts.push_back(
        fmt::format("{} ({} levels, within)", r.design.withinNames[f], r.withinLevels[f].size()));
  }
  std::string out =
      line(fmt::format("{} (Type {} sums of squares): {} ~ {}", designTitle(r.request),
                       typeName(r.request.type), r.request.dv, fmt::join(factorParts, " x ")));
  const std::string unitNoun = r.request.subject ? "subject" : "observation";
  out += line(fmt::format("{}{}, {}", counted(a.units, unitNoun),
                          r.request.subject ? " (" + *r.request.subject + ")" : "",
                          rowsFromFiles(r.source)));
  if (r.aggregated) {
    out += line(fmt::format("{} rows averaged to one value per subject{}", r.rowsUsed,
                            r.withinLevels.empty() ? "" : " and within cell"));
  }
  if (!r.betweenLevels.empty()) {
    const std::vector<std::size_t>& sizes = r.unitsPerBetweenCell;
    const bool balanced = std::equal(sizes.begin() + 1, sizes.end(), sizes.begin());
    std::vector<std::size_t> counts;
    for (const auto& levels : r.betweenLevels) {
      counts.push_back(levels.size());
    }
    std::vector<std::string> parts;
    for (std::size_t c = 0; c < sizes.size(); ++c) {
      const std::vector<std::size_t> levels = cellLevels(c, counts);
      std::vector<std::string> names;
      for (std::size_t f = 0; f < levels.size(); ++f) {
        names.push_back(r.betweenLevels[f][levels[f]]);
      }
      parts.push_back(fmt::format("{} {}", fmt::join(names, ":"), sizes[c]));
    }
    out += line(fmt::format("{} per between cell{}: {}",
                            r.request.subject ? "Subjects" : "Observations",
                            balanced ? " (balanced)" : " (unbalanced)", fmt::join(parts, ", ")));
  }
  out += '\n';

  Rows anova = {
      {"Effect", "Df", "Df res", "Sum Sq", "Error SS", "MSE", "F value", "Pr(>F)", "ges", "pes"}};
  for (const FactorialEffect& e : a.effects) {
    anova.push_back({analysis::effectName(e, r.design), human(e.df1), human(e.df2), human(e.ss),
                     human(e.ssError), human(e.ssError / e.df2), human(e.f), humanP(e.p),
                     human(e.generalizedEta2, 4), human(e.partialEta2, 4)});
  }
  out += table(anova);

  bool anySphericity = false;
  Rows sphericity = {{"Effect", "Mauchly W", "p", "GG eps", "Pr(>F[GG])", "HF eps", "Pr(>F[HF])"}};
  for (const FactorialEffect& e : a.effects) {
    if (sphericityApplies(e)) {
      anySphericity = true;
      sphericity.push_back({analysis::effectName(e, r.design), human(e.mauchlyW),
                            e.mauchlyP ? humanP(*e.mauchlyP) : "NA", human(e.ggEpsilon),
                            humanP(*e.ggP), human(e.hfEpsilon), e.hfP ? humanP(*e.hfP) : "NA"});
    }
  }
  if (anySphericity) {
    out += '\n';
    out += line("Sphericity (within terms of more than one contrast; Huynh-Feldt epsilon above "
                "1 uses 1 for its p):");
    out += table(sphericity);
  } else if (!r.withinLevels.empty()) {
    out += '\n';
    out += line("Sphericity: every within term has one contrast (two levels): nothing to "
                "correct");
  }

  if (r.withinLevels.empty()) {
    out += '\n';
    Rows omega = {{"Effect", "partial omega^2"}};
    for (const FactorialEffect& e : a.effects) {
      omega.push_back({analysis::effectName(e, r.design), human(e.partialOmega2, 4)});
    }
    out += table(omega);
  }

  out += '\n';
  out += line("APA:");
  for (const FactorialEffect& e : a.effects) {
    out += line(fmt::format("{}: {}", analysis::effectName(e, r.design), apaLine(e)));
    if (!e.partialEta2Interval) {
      out += line("  (no partial eta^2 interval: F is beyond the noncentral F's reach)");
    }
  }
  if (r.means) {
    const analysis::FactorialMeans& m = *r.means;
    const std::vector<std::string>& names = meansLevels(r);
    out += '\n';
    out += line(fmt::format("Estimated marginal means of {} (between cells weighted equally; SE "
                            "from the residual covariance, as emmeans on the multivariate "
                            "model):",
                            *r.request.emmeans));
    Rows means = {{*r.request.emmeans, "emmean", "SE", "df", "95% CI low", "95% CI high"}};
    for (std::size_t i = 0; i < m.levels.size(); ++i) {
      const auto& l = m.levels[i];
      means.push_back(
          {names[i], human(l.mean), human(l.se), human(l.df), human(l.ciLow), human(l.ciHigh)});
    }
    out += table(means);
    out += '\n';
    out += line(fmt::format("Pairwise comparisons (first - second; p adjusted: {}):",
                            adjustName(m.adjust)));
    Rows pairs = {{"contrast", "estimate", "SE", "df", "t ratio", "p", "p adjusted"}};
    for (const analysis::EmmPair& p : m.pairs) {
      pairs.push_back({names[p.first] + " - " + names[p.second], human(p.estimate), human(p.se),
                       human(p.df), human(p.t), humanP(p.p), humanP(p.pAdjusted)});
    }
    out += table(pairs);
  }
  out += '\n';
  out += line(excludedLine(r.excludedMissing));
  return out;
}

} // namespace depthcue::reports
