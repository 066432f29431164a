#include "depthcue/reports/one_way.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/core/quoted_text.hpp"

#include <cmath>
#include <fmt/format.h>

namespace depthcue::reports {

namespace {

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

} // namespace

std::optional<TestChoice> testChoiceNamed(std::string_view name) {
  TestChoice choice;
  if (name == "welch") {
    choice.welch = true;
  } else if (name == "levene") {
    choice.levene = true;
  } else if (name == "brown-forsythe") {
    choice.brownForsythe = true;
  } else if (name == "all") {
    choice.welch = choice.levene = choice.brownForsythe = choice.all = true;
  } else if (name != "anova") {
    return std::nullopt;
  }
  return choice;
}

OneWayReport oneWayReport(const results::Table& table, const std::string& dv,
                          const std::string& factor, const std::vector<results::RowFilter>& filters,
                          const TestChoice& choice) {
  OneWayReport report;
  report.dv = dv;
  report.factor = factor;
  const std::size_t dvColumn = table.columnIndex(dv);
  const std::size_t factorColumn = table.columnIndex(factor);
  const std::vector<std::size_t> rows = selectRows(table, filters, report.source);

  const results::Grouping grouping = results::groupRows(table, rows, factorColumn);
  report.excludedMissing = grouping.missing.size();
  std::vector<analysis::Group> groups;
  for (const results::RowGroup& g : grouping.groups) {
    results::NumericColumn column = results::numericColumn(table, g.rows, dvColumn);
    report.excludedMissing += column.missing;
    if (column.values.empty()) {
      throw InputError(fmt::format("{} {} has no value of {} left after excluding {} missing",
                                   escapedText(factor), quotedText(g.level), quotedText(dv),
                                   column.missing));
    }
    groups.push_back(analysis::Group{g.level, std::move(column.values)});
  }
  if (groups.size() < 2) {
    throw InputError(fmt::format(
        "factor {} has {} level{} in the selected rows; a one-way ANOVA needs at least two",
        quotedText(factor), groups.size(),
        groups.size() == 1 ? fmt::format(" ({})", quotedText(groups.front().name)) : "s"));
  }
  for (const analysis::Group& g : groups) {
    report.groups.push_back(analysis::describe(g));
  }
  report.anova = analysis::oneWayAnova(groups);
  if (std::isfinite(report.anova.f)) {
    // An extra of the ANOVA: where the noncentral F cannot be inverted (F of 1e12 from
    // nearly noise-free data) the table still stands, with a note.
    try {
      report.eta2Interval = analysis::etaSquaredInterval(report.anova.f, report.anova.dfBetween,
                                                         report.anova.dfWithin);
    } catch (const DomainError& e) {
      report.notes.push_back(fmt::format("not computed: {}", e.what()));
    }
  }
  if (choice.postHoc) {
    report.marginalMeans = analysis::marginalMeans(groups);
    report.comparisons = analysis::pairwiseComparisons(groups, *choice.postHoc, choice.adjust);
  }
  report.welch = optionalTest<analysis::WelchAnova>(
      choice.welch, choice.all, [&] { return analysis::welchAnova(groups); }, report.notes);
  report.levene = optionalTest<analysis::VarianceTest>(
      choice.levene, choice.all, [&] { return analysis::leveneTest(groups); }, report.notes);
  report.brownForsythe = optionalTest<analysis::VarianceTest>(
      choice.brownForsythe, choice.all, [&] { return analysis::brownForsytheTest(groups); },
      report.notes);
  return report;
}

} // namespace depthcue::reports
