// What an adaptive track reports at its end (adaptive_summary.hpp), against sequences worked
// out by hand.
#include "protocol_fixture.hpp"

#include "depthcue/experiments/adaptive_summary.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <string>

using namespace depthcue;
using namespace depthcue::experiments;

namespace {

AdaptiveTracks tracksOf(const std::string& tracksXml) {
  return AdaptiveTracks(
      test::protocolWith("<adaptive interleave=\"alternate\">" + tracksXml + "</adaptive>"));
}

void answer(AdaptiveTracks& tracks, std::size_t track, const std::string& answers) {
  for (const char a : answers) {
    tracks.record(track, a == '1');
  }
}

} // namespace

TEST_CASE("a staircase's threshold is the mean and SD of its last k reversals, as by hand") {
  // 1-up-2-down from 10, steps 4, 2, 1 (one smaller per reversal):
  //   1 1 -> 6; 0 at 6 reverses (step 2) -> 8; 0 -> 10; 1 1 at 10 reverse (step 1) -> 9;
  //   0 at 9 reverses -> 10; 1 1 at 10 reverse -> 9.
  // Reversals 6, 10, 9, 10; the last three: mean 29/3, SD sqrt(((1/3)² + (2/3)² + (1/3)²)/2).
  AdaptiveTracks tracks = tracksOf(R"(<staircase id="s" parameter="depthMm" start="10" up="1" )"
                                   R"(down="2" stepSizes="4 2 1" min="0" max="20" )"
                                   R"(maxTrials="20" thresholdReversals="3"/>)");
  answer(tracks, 0, "110011011");
  const TrackSummary s = summarizeTrack(tracks, 0);
  REQUIRE(s.staircase);
  const StaircaseEstimate& e = *s.staircase;
  CHECK(e.reversalLevels == std::vector<double>{6, 10, 9, 10});
  CHECK(e.k == 3);
  REQUIRE(e.mean);
  CHECK(*e.mean == Approx(29.0 / 3.0).epsilon(1e-15));
  REQUIRE(e.sd);
  CHECK(*e.sd == Approx(1.0 / std::sqrt(3.0)).epsilon(1e-15));
  CHECK(e.convergenceLevel == 9.0);
  CHECK(*s.estimate() == *tracks.threshold(0)); // the session's own threshold
  CHECK(s.trials == 9);
  CHECK(s.maxTrials == 20);
  CHECK_FALSE(s.finished);
  CHECK(s.stopRule == "cut short after 9 of 20 trials");
  CHECK(trackSummaryLine(s) ==
        "track s (staircase, depthMm): threshold 9.66667, mean of the last 3 of 4 reversals "
        "(SD 0.57735); converged to 9; cut short after 9 of 20 trials");
}

TEST_CASE("a staircase with fewer reversals than k reports no threshold and says why") {
  AdaptiveTracks tracks = tracksOf(R"(<staircase id="s" parameter="depthMm" start="10" up="1" )"
                                   R"(down="2" stepSizes="4 2 1" min="0" max="20" )"
                                   R"(maxTrials="6" thresholdReversals="3"/>)");
  answer(tracks, 0, "110011"); // reversals at 6 and 10 only
  const TrackSummary s = summarizeTrack(tracks, 0);
  CHECK(s.staircase->reversalLevels == std::vector<double>{6, 10});
  CHECK_FALSE(s.staircase->mean);
  CHECK_FALSE(s.staircase->sd);
  CHECK_FALSE(s.estimate());
  CHECK(s.finished);
  CHECK(s.stopRule == "finished: 6 of 6 trials");
  CHECK(trackSummaryLine(s) == "track s (staircase, depthMm): no threshold: 2 reversals of the 3 "
                               "it averages; converged to 9; finished: 6 of 6 trials");
  CHECK(trackSummaryJson(s) ==
        R"({"id": "s", "parameter": "depthMm", "procedure": "staircase", "trials": 6, )"
        R"("max_trials": 6, "finished": true, "stop": "finished: 6 of 6 trials", )"
        R"("estimate": null, "scale": "linear", "k": 3, "reversals": 2, "sd": null, )"
        R"("sd_units": "level", "convergence_level": 9, "reversal_levels": [6, 10]})");
}

TEST_CASE("a log-scale staircase averages its reversals in log10: the geometric mean") {
  // 1-up-1-down from 10 in steps of 0.1 log10: 1 -> 10^0.9; 0 there reverses -> 10; 1 at 10
  // reverses. Reversals 10^0.9 and 10: geometric mean 10^0.95, SD 0.1/√2 in log10.
  AdaptiveTracks tracks = tracksOf(R"(<staircase id="g" parameter="depthMm" start="10" up="1" )"
                                   R"(down="1" stepSizes="0.1" scale="log" min="0.1" max="100" )"
                                   R"(maxTrials="20" stopReversals="2" thresholdReversals="2"/>)");
  answer(tracks, 0, "101");
  const TrackSummary s = summarizeTrack(tracks, 0);
  CHECK(s.logScale());
  CHECK(*s.estimate() == Approx(std::pow(10.0, 0.95)).epsilon(1e-14));
  CHECK(*s.staircase->sd == Approx(0.1 / std::sqrt(2.0)).epsilon(1e-12));
  CHECK(s.finished);
  CHECK(s.stopRule == "finished: 2 reversals after 3 trials");
  CHECK_THAT(trackSummaryLine(s), Catch::Contains("threshold 8.91251, geometric mean of the last 2 "
                                                  "of 2 reversals (SD 0.0707107 log10)"));
}

TEST_CASE("a QUEST track reports its posterior mean, SD, mode and 95 % credible interval") {
  AdaptiveTracks tracks = tracksOf(R"(<quest id="q" parameter="depthMm" startLevel="15" )"
                                   R"(startSdLog10="0.5" gamma="0.5" min="1" max="100" )"
                                   R"(maxTrials="8"/>)");
  answer(tracks, 0, "11011101");
  const TrackSummary s = summarizeTrack(tracks, 0);
  REQUIRE(s.quest);
  const Quest& q = *tracks.quest(0);
  CHECK(s.quest->meanLog10 == q.meanLog10());
  CHECK(s.quest->sdLog10 == q.sdLog10());
  CHECK(s.quest->modeLog10 == q.modeLog10());
  CHECK(s.quest->lowLog10 == q.quantileLog10(0.025));
  CHECK(s.quest->highLog10 == q.quantileLog10(0.975));
  // The interval holds the mean and is about ±1.96 SD wide (the posterior is near normal).
  CHECK(s.quest->lowLog10 < s.quest->meanLog10);
  CHECK(s.quest->highLog10 > s.quest->meanLog10);
  CHECK((s.quest->highLog10 - s.quest->lowLog10) / (2.0 * 1.96 * s.quest->sdLog10) ==
        Approx(1.0).margin(0.15));
  CHECK(*s.estimate() == Approx(std::pow(10.0, q.meanLog10())).epsilon(1e-15));
  CHECK(s.finished);
  CHECK(s.stopRule == "finished: 8 of 8 trials");
  CHECK_THAT(trackSummaryLine(s), Catch::StartsWith("track q (QUEST, depthMm): threshold "));
  CHECK_THAT(trackSummaryLine(s), Catch::Contains(", 95 % credible interval ["));
  CHECK_THAT(trackSummaryJson(s), Catch::Contains("\"procedure\": \"quest\""));
  CHECK_THAT(trackSummaryJson(s), Catch::Contains("\"ci95_low_log10\": "));
}

TEST_CASE("QUEST's quantile interpolates the posterior's cumulative sum between grid points") {
  // Before any trial the posterior is the prior: normal, mean log10 15, SD 0.5, on a grid of
  // 0.01. The cumulative sum at a grid point includes that point's mass (it is the continuous
  // CDF half a grain further on), so the interpolated quantile sits half a grain below the
  // continuous one, between grid points; the rule it replaces returned a grid point.
  AdaptiveTracks tracks = tracksOf(R"(<quest id="q" parameter="depthMm" startLevel="15" )"
                                   R"(startSdLog10="0.5" gamma="0.5" min="1" max="100" )"
                                   R"(maxTrials="8"/>)");
  const Quest& q = *tracks.quest(0);
  const double mu = std::log10(15.0);
  for (const auto& [p, z] : {std::pair{0.025, -1.959963984540054}, std::pair{0.5, 0.0},
                             std::pair{0.975, 1.959963984540054}}) {
    INFO("p " << p);
    CHECK(q.quantileLog10(p) == Approx(mu + z * 0.5 - 0.005).margin(2e-4));
  }
}

TEST_CASE("a staircase without thresholdReversals averages its last 6 reversals, or all it stops "
          "at") {
  const auto k = [](const std::string& stop) {
    const auto p = test::protocolWith(
        R"(<adaptive interleave="alternate"><staircase id="s" parameter="depthMm" start="10" )"
        R"(up="1" down="2" )"
        R"(stepSizes="1" min="0" max="20" maxTrials="50")" +
        stop + "/></adaptive>");
    return summarizeTrack(AdaptiveTracks(p), 0).staircase->k;
  };
  CHECK(k("") == protocols::kDefaultThresholdReversals);
  CHECK(protocols::kDefaultThresholdReversals == 6);
  CHECK(k(R"( stopReversals="12")") == 6);
  CHECK(k(R"( stopReversals="4")") == 4);
}
