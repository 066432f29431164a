#pragma once

// `depthcue analyze FILE... --rank-test rank-sum|signed-rank|kruskal-wallis|friedman`: the rank
// tests of analysis/rank_tests.hpp on the --dv column by the levels of --factor; the
// within-subject ones (signed-rank, friedman) on each --subject's mean per level.

#include "depthcue/analysis/rank_tests.hpp"
#include "depthcue/reports/format.hpp"
#include "depthcue/reports/json_layout.hpp"
#include "depthcue/reports/row_source.hpp"
#include "depthcue/results/table.hpp"

#include <optional>
#include <string>
#include <vector>

namespace depthcue::reports {

enum class RankTestKind { RankSum, SignedRank, KruskalWallis, Friedman };
std::optional<RankTestKind> rankTestKindNamed(std::string_view name);
std::string_view rankTestKindName(RankTestKind kind);
// Whether the test pairs the levels within subjects (signed-rank, Friedman).
bool withinSubjects(RankTestKind kind);

struct RankTestRequest {
  RankTestKind kind = RankTestKind::RankSum;
  std::string dv, factor;
  std::optional<std::string> subject; // signed-rank and friedman
};

struct RankTestReport {
  RankTestRequest request;
  RowSource source;
  std::size_t excludedMissing = 0;
  std::vector<std::string> levels;
  std::size_t aggregatedRows = 0; // within subjects: rows averaged into subject means (0: none)
  std::size_t subjects = 0;       // within subjects: subjects (signed-rank's n counts nonzero
                                  // differences only)
  analysis::RankTest result;
};

// Throws InputError for unknown columns, a factor with the wrong number of levels (two for
// rank-sum and signed-rank, at least two otherwise), a subject missing a level, and the
// analysis's DomainErrors.
RankTestReport rankTestReport(const results::Table& table, const RankTestRequest& request,
                              const std::vector<results::RowFilter>& filters);

Json toJson(const RankTestReport& report);
std::string render(const RankTestReport& report, Format format);

} // namespace depthcue::reports
