#include "level_cells.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/core/quoted_text.hpp"

#include "depthcue/results/csv_field.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>

namespace depthcue::reports::detail {

std::vector<results::RowGroup> factorLevels(const results::Table& table,
                                            const std::vector<std::size_t>& rows,
                                            const std::string& factor, std::size_t least,
                                            std::size_t most, const std::string& test,
                                            std::size_t& missing) {
  results::Grouping g = results::groupRows(table, rows, table.columnIndex(factor));
  missing += g.missing.size();
  const std::size_t count = g.groups.size();
  if (count < least || count > most) {
    std::string levels;
    for (std::size_t i = 0; i < count && i < 5; ++i) {
      levels += (i == 0 ? "" : ", ") + quotedShortText(g.groups[i].level);
    }
    const std::string number = least == 2 ? "two" : std::to_string(least);
    const std::string wanted =
        least == most ? "exactly " + number + (least == 2 ? " (--where can keep two)" : "")
                      : "at least " + number;
    throw InputError(fmt::format("--factor {} has {} level{} in the selected rows{}; {} "
                                 "compares {}",
                                 quotedText(factor), count, count == 1 ? "" : "s",
                                 levels.empty() ? "" : " (" + levels + ")", test, wanted));
  }
  return std::move(g.groups);
}

SubjectCells subjectCells(const results::Table& table, const std::vector<results::RowGroup>& levels,
                          const std::string& dv, const std::string& factor,
                          const std::string& subject, const std::string& test,
                          std::size_t& missing) {
  const std::size_t dvColumn = table.columnIndex(dv);
  const std::size_t subjectColumn = table.columnIndex(subject);
  SubjectCells cells;
  std::map<std::string, std::size_t> index;
  std::vector<std::vector<std::pair<double, std::size_t>>> sums;
  for (std::size_t level = 0; level < levels.size(); ++level) {
    const results::NumericColumn values =
        results::numericColumn(table, levels[level].rows, dvColumn);
    missing += values.missing;
    for (std::size_t i = 0; i < values.values.size(); ++i) {
      const std::string_view id = table.cell(values.rows[i], subjectColumn);
      if (results::isMissing(id)) {
        ++missing;
        continue;
      }
      auto [it, added] = index.try_emplace(std::string(id), cells.subjects.size());
      if (added) {
        cells.subjects.emplace_back(id);
        sums.emplace_back(levels.size(), std::pair<double, std::size_t>{0.0, 0});
      }
      sums[it->second][level].first += values.values[i];
      ++sums[it->second][level].second;
    }
  }
  for (std::size_t s = 0; s < cells.subjects.size(); ++s) {
    std::vector<double> means;
    for (std::size_t level = 0; level < levels.size(); ++level) {
      const auto& [sum, n] = sums[s][level];
      if (n == 0) {
        throw InputError(fmt::format("--subject {}: subject {} has no value of {} at {} {}; {} "
                                     "needs every subject at every level (--where can leave "
                                     "the subject out)",
                                     quotedText(subject), quotedShortText(cells.subjects[s]),
                                     quotedText(dv), quotedText(factor),
                                     quotedShortText(levels[level].level), test));
      }
      means.push_back(sum / static_cast<double>(n));
      cells.rowsUsed += n;
    }
    cells.means.push_back(std::move(means));
  }
  return cells;
}

void checkAnswer(const results::Table& table, std::size_t row, const std::string& correct,
                 std::size_t correctColumn, double answer,
                 const std::optional<std::string>& totalName, std::size_t totalColumn,
                 double total) {
  const auto at = [&](const std::string& column) {
    return table.sourceLocation(row, fmt::format("column {}", quotedText(column)));
  };
  const std::string_view answerText = table.cell(row, correctColumn);
  if (!totalName) {
    if (answer != 0.0 && answer != 1.0) {
      throw InputError(fmt::format("{} is not 0 or 1", quotedText(answerText)), at(correct));
    }
    return;
  }
  // Counts are whole numbers below 2^53, where a double holds every integer exactly.
  constexpr double kMaxCount = 9007199254740992.0;
  if (!(total >= 1.0 && total <= kMaxCount && total == std::floor(total))) {
    throw InputError(fmt::format("{} is not a whole number of trials >= 1",
                                 quotedText(table.cell(row, totalColumn))),
                     at(*totalName));
  }
  if (!(answer >= 0.0 && answer == std::floor(answer))) {
    throw InputError(
        fmt::format("{} is not a whole number of correct trials", quotedText(answerText)),
        at(correct));
  }
  if (answer > total) {
    throw InputError(fmt::format("{} correct trials exceed the {} trials in column {}", answerText,
                                 table.cell(row, totalColumn), quotedText(*totalName)),
                     at(correct));
  }
}

std::vector<std::string> orderedLevels(const std::set<std::string>& distinct) {
  std::vector<std::string> levels(distinct.begin(), distinct.end());
  const bool numeric = std::all_of(levels.begin(), levels.end(), [](const std::string& l) {
    return results::parseNumber(l).has_value();
  });
  if (numeric) {
    std::stable_sort(levels.begin(), levels.end(), [](const std::string& a, const std::string& b) {
      return *results::parseNumber(a) < *results::parseNumber(b);
    });
  }
  return levels;
}

} // namespace depthcue::reports::detail
