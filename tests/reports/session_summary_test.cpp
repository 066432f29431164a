// The demo's summaries of session files: per condition and per session, with one median.

#include "depthcue/analysis/descriptives.hpp"
#include "depthcue/reports/session_summary.hpp"
#include "depthcue/results/csv_reader.hpp"

#include <catch2/catch.hpp>
#include <string>

using namespace depthcue;

namespace {

// Two sessions on two displays; practice rows (practice = 1) are left out of every summary.
const std::string sessions = "session,subject,display_kind,practice,stimulus_level,correct,"
                             "reaction_time_ms\n"
                             "s1,S01,light-field,1,10,0,9000\n"
                             "s1,S01,light-field,0,10,1,400\n"
                             "s1,S01,light-field,0,10,0,600\n"
                             "s1,S01,light-field,0,20,1,500\n"
                             "s1,S01,light-field,0,20,1,\n"
                             "s2,S01,monitor-2d,0,10,0,700\n"
                             "s2,S01,monitor-2d,0,,1,800\n";

} // namespace

TEST_CASE("the summaries' median of an even count is the mean of the middle two") {
  CHECK_FALSE(analysis::median({}));
  CHECK(*analysis::median({3.0}) == 3.0);
  CHECK(*analysis::median({4.0, 1.0, 3.0}) == 3.0);
  // Deliberately so in the per-condition table too, which used the upper middle value before
  // the reports library (the per-session scores always took the mean of the two).
  CHECK(*analysis::median({4.0, 1.0, 3.0, 2.0}) == 2.5);
}

TEST_CASE("per-condition summaries count main trials by display and level") {
  const auto conditions = reports::conditionSummaries(results::parseCsv(sessions, "s.csv"));
  REQUIRE(conditions.size() == 4);
  CHECK(conditions[0].displayKind == "light-field");
  CHECK(*conditions[0].level == 10);
  CHECK(conditions[0].trials == 2);
  CHECK(*conditions[0].proportionCorrect == 0.5);
  CHECK(*conditions[0].medianRtMs == 500); // practice's 9000 ms left out
  CHECK(*conditions[1].medianRtMs == 500); // the missing reaction time is skipped
  CHECK_FALSE(conditions[2].level);        // a missing level sorts first
  CHECK(conditions[3].displayKind == "monitor-2d");
  CHECK(reports::conditionText(conditions) ==
        "per condition (main trials, all subjects):\n"
        "  display             level  trials    correct   median rt ms\n"
        "  light-field            10       2      50.0%          500.0\n"
        "  light-field            20       2     100.0%          500.0\n"
        "  monitor-2d              -       1     100.0%          800.0\n"
        "  monitor-2d             10       1       0.0%          700.0\n");
}

TEST_CASE("per-session scores are a CSV table that analyze reads") {
  const auto scores = reports::sessionScores(results::parseCsv(sessions, "s.csv"));
  const std::string csv = reports::sessionScoresCsv(scores);
  CHECK(csv == "session,subject,display_kind,proportion_correct,median_rt_ms\n"
               "s1,S01,light-field,0.75,500\n"
               "s2,S01,monitor-2d,0.5,750\n");
  CHECK(results::parseCsv(csv, "summary.csv").rowCount() == 2);
}
