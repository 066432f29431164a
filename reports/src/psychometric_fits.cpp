#include "depthcue/reports/psychometric_fits.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/core/quoted_text.hpp"
#include "level_cells.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <iterator>
#include <map>

namespace depthcue::reports {

namespace {

using results::Table;

// Per-level counts of one group's rows: trial rows (level, 0/1 correct) or, with a total
// column, count rows (level, correct trials, trials); rows with a missing cell are counted in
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
    detail::checkAnswer(table, row, request.correct, correctColumn, *answer, request.total,
                        totalColumn, *total);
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

} // namespace

std::string_view shapeName(analysis::PsychometricShape shape) {
  switch (shape) {
  case analysis::PsychometricShape::Logistic:
    return "logistic";
  case analysis::PsychometricShape::Weibull:
    return "weibull";
  case analysis::PsychometricShape::Gauss:
    break;
  }
  return "gauss";
}

std::optional<analysis::PsychometricShape> shapeNamed(std::string_view name) {
  for (const auto shape :
       {analysis::PsychometricShape::Gauss, analysis::PsychometricShape::Logistic,
        analysis::PsychometricShape::Weibull}) {
    if (shapeName(shape) == name) {
      return shape;
    }
  }
  return std::nullopt;
}

FitReport fitReport(const Table& table, const FitRequest& request,
                    const std::vector<results::RowFilter>& filters) {
  FitReport report;
  report.request = request;
  // Unknown columns are reported before anything else.
  table.columnIndex(request.level);
  table.columnIndex(request.correct);
  if (request.total) {
    table.columnIndex(*request.total);
  }
  const std::vector<std::size_t> rows = selectRows(table, filters, report.source);

  std::vector<results::RowGroup> groups;
  if (request.by) {
    results::Grouping grouping = results::groupRows(table, rows, table.columnIndex(*request.by));
    report.excludedMissing += grouping.missing.size();
    groups = std::move(grouping.groups);
  } else {
    groups.push_back(results::RowGroup{"all", rows});
  }
  if (request.compare && !request.by) {
    throw InputError("--compare tests the --by groups against each other: give --by COLUMN");
  }
  std::vector<std::vector<analysis::LevelCount>> allCounts;
  for (const results::RowGroup& g : groups) {
    const std::vector<analysis::LevelCount> counts =
        groupCounts(table, request, g.rows, report.excludedMissing);
    allCounts.push_back(counts);
    if (counts.empty()) {
      throw InputError(fmt::format("group {} has no {} left after excluding missing values",
                                   quotedText(g.level), request.total ? "row" : "trial"));
    }
    try {
      report.fits.push_back(
          GroupFit{g.level, analysis::fitPsychometric(counts, request.options), counts});
    } catch (DomainError& e) {
      e.withContext(fmt::format("group {}", quotedText(g.level)));
      throw;
    }
  }
  if (request.perSubject) {
    if (!request.by) {
      throw InputError("--per-subject compares the --by groups within subjects: give --by "
                       "COLUMN");
    }
    SubjectThresholds out;
    for (const GroupFit& g : report.fits) {
      out.groups.push_back(g.group);
    }
    const results::Grouping bySubject =
        results::groupRows(table, rows, table.columnIndex(*request.perSubject));
    analysis::PsychometricOptions plain = request.options;
    plain.bootstrapSamples = 0;
    for (const results::RowGroup& s : bySubject.groups) {
      std::vector<double> thresholds;
      std::string why;
      for (std::size_t gi = 0; gi < groups.size() && why.empty(); ++gi) {
        std::vector<std::size_t> both;
        std::set_intersection(s.rows.begin(), s.rows.end(), groups[gi].rows.begin(),
                              groups[gi].rows.end(), std::back_inserter(both));
        std::size_t ignored = 0;
        const auto counts = groupCounts(table, request, both, ignored);
        if (counts.size() < 2) {
          why = fmt::format("group {}: fewer than two levels", quotedText(groups[gi].level));
          break;
        }
        try {
          const analysis::PsychometricFit fit = analysis::fitPsychometric(counts, plain);
          if (!fit.converged || !fit.threshold) {
            why = fmt::format("group {}: {}", quotedText(groups[gi].level),
                              fit.note.empty() ? "no threshold" : fit.note);
          } else {
            thresholds.push_back(*fit.threshold);
          }
        } catch (const DomainError& e) {
          why = fmt::format("group {}: {}", quotedText(groups[gi].level), e.what());
        }
      }
      if (why.empty()) {
        out.subjects.push_back(s.level);
        out.thresholds.push_back(std::move(thresholds));
      } else {
        out.excluded.push_back(fmt::format("{} ({})", quotedShortText(s.level), why));
      }
    }
    if (out.subjects.size() < 2 || out.groups.size() < 2) {
      throw InputError(fmt::format(
          "--per-subject {}: {} subject{} with a threshold in each of the {} group{}; the "
          "within-subject test needs at least two of each{}",
          quotedText(*request.perSubject), out.subjects.size(), out.subjects.size() == 1 ? "" : "s",
          out.groups.size(), out.groups.size() == 1 ? "" : "s",
          out.excluded.empty() ? "" : fmt::format(" (left out first: {})", out.excluded.front())));
    }
    if (out.groups.size() == 2) {
      std::vector<double> a, b;
      for (const auto& t : out.thresholds) {
        a.push_back(t[0]);
        b.push_back(t[1]);
      }
      out.paired = analysis::pairedTTest(a, b);
    } else {
      out.rm = analysis::rmAnova(out.thresholds);
    }
    report.perSubject = std::move(out);
  }
  if (request.compare) {
    if (report.fits.size() < 2) {
      throw InputError(fmt::format("--compare: --by {} has one group in the selected rows; the "
                                   "tests compare at least two",
                                   quotedText(*request.by)));
    }
    for (const GroupFit& g : report.fits) {
      if (!g.fit.converged || !g.fit.threshold) {
        throw DomainError(fmt::format("group {}: its own fit did not converge ({}), so "
                                      "--compare has no separate model to test against",
                                      quotedText(g.group), g.fit.note));
      }
    }
    report.comparison = analysis::comparePsychometric(allCounts, request.options);
  }
  return report;
}

} // namespace depthcue::reports
