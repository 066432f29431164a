#pragma once

// Internal to reports: the levels of a factor and, within subjects, one value per subject
// and level — what the t-tests and the rank tests both take from pooled rows.

#include "depthcue/results/row_selection.hpp"
#include "depthcue/results/table.hpp"

#include <cstddef>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace depthcue::reports::detail {

// The levels of `factor` among `rows` in order of first appearance; rows whose factor cell is
// missing are counted in `missing`. InputError unless there are between `least` and `most`
// levels: "--factor 'g' has 3 levels in the selected rows ('a', 'b', 'c'); <test> compares
// exactly two (--where can keep two)".
std::vector<results::RowGroup> factorLevels(const results::Table& table,
                                            const std::vector<std::size_t>& rows,
                                            const std::string& factor, std::size_t least,
                                            std::size_t most, const std::string& test,
                                            std::size_t& missing);

// Each subject's mean of `dv` at each level: means[s][level], subjects in order of first
// appearance. Missing dv or subject cells are counted in `missing`; a subject without a
// value at some level is an InputError naming both.
struct SubjectCells {
  std::vector<std::string> subjects;
  std::vector<std::vector<double>> means;
  std::size_t rowsUsed = 0; // rows averaged into the means
};
SubjectCells subjectCells(const results::Table& table, const std::vector<results::RowGroup>& levels,
                          const std::string& dv, const std::string& factor,
                          const std::string& subject, const std::string& test,
                          std::size_t& missing);

// One row's answer, as the fits and the GLMM read them: `answer` a 0/1 value of column
// `correct` (no total column), or a whole count of correct trials out of `total`, a whole
// number >= 1 of column `*totalName`. InputError located at the cell otherwise.
void checkAnswer(const results::Table& table, std::size_t row, const std::string& correct,
                 std::size_t correctColumn, double answer,
                 const std::optional<std::string>& totalName, std::size_t totalColumn,
                 double total);

// The levels in table order: numeric when every level is a finite number (the reader's own
// parseNumber, so "nan" and "inf" stay text), else by bytes (R's factor order in the C locale;
// under a language locale R collates, so "Mono" and "lf" can swap).
std::vector<std::string> orderedLevels(const std::set<std::string>& distinct);

} // namespace depthcue::reports::detail
