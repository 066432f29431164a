#include "protocol_fixture.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/core/random.hpp"
#include "depthcue/experiments/trial_plan.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <map>
#include <set>

using namespace depthcue;
using namespace depthcue::experiments;
using depthcue::test::protocolWith;

namespace {

const std::string kThreeDepths = R"(<conditions>
    <factor name="depthMm"><level value="100"/><level value="50"/><level value="20"/></factor>
  </conditions>)";

const std::string kFourConditions = R"(<conditions>
    <factor name="rendering"><level value="xray"/><level value="mip"/></factor>
    <factor name="speed"><level value="slow"/><level value="fast"/></factor>
  </conditions>)";

std::vector<std::size_t> conditionsOf(const TrialPlan& plan) {
  std::vector<std::size_t> c;
  for (const PlannedTrial& t : plan.trials) {
    c.push_back(t.condition);
  }
  return c;
}

// The seed formula of core/random.hpp written out again, so the plan is checked against the
// documented derivation rather than against itself.
std::uint64_t expectedTrialSeed(std::uint64_t protocolSeed, int subject, std::uint64_t index) {
  const std::uint64_t session = mix64(protocolSeed ^ mix64(static_cast<std::uint64_t>(subject)));
  return mix64(mix64(session) ^ (index * 0xD1B54A32D192ED03ULL));
}

} // namespace

TEST_CASE("Sequential order gives each condition's repetitions back to back, in level order") {
  const auto p = protocolWith(kThreeDepths + R"(<design repetitions="2" order="sequential"/>)");
  const TrialPlan plan = planTrials(p, 3);
  CHECK(conditionsOf(plan) == std::vector<std::size_t>{0, 0, 1, 1, 2, 2});
  REQUIRE(plan.conditions.size() == 3);
  CHECK(*plan.conditions[2].level("depthMm") == "20");
  CHECK(plan.conditions[1].label() == "depthMm=50");
  CHECK(plan.blockCount == 1);
  for (std::size_t i = 0; i < plan.trials.size(); ++i) {
    CHECK(plan.trials[i].index == i);
    CHECK(plan.trials[i].block == 1);
    CHECK_FALSE(plan.trials[i].practice);
    CHECK(plan.trials[i].seed == expectedTrialSeed(42, 3, i));
  }
}

TEST_CASE("Conditions cross the factors with the last factor varying fastest") {
  const auto p = protocolWith(kFourConditions + R"(<design repetitions="1" order="sequential"/>)");
  const TrialPlan plan = planTrials(p, 1);
  REQUIRE(plan.conditions.size() == 4);
  CHECK(plan.conditions[0].label() == "rendering=xray, speed=slow");
  CHECK(plan.conditions[1].label() == "rendering=xray, speed=fast");
  CHECK(plan.conditions[2].label() == "rendering=mip, speed=slow");
  CHECK(plan.conditions[3].label() == "rendering=mip, speed=fast");
}

TEST_CASE("A shuffled plan keeps every trial, is reproducible and differs between subjects") {
  const auto p = protocolWith(kThreeDepths + R"(<design repetitions="10" order="shuffled"/>)");
  const TrialPlan a = planTrials(p, 1);
  const TrialPlan again = planTrials(p, 1);
  const TrialPlan b = planTrials(p, 2);
  CHECK(conditionsOf(a) == conditionsOf(again));
  CHECK(conditionsOf(a) != conditionsOf(b));
  auto sorted = conditionsOf(a);
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::size_t> expected;
  for (std::size_t c = 0; c < 3; ++c) {
    expected.insert(expected.end(), 10, c);
  }
  CHECK(sorted == expected);
  const auto sequential =
      protocolWith(kThreeDepths + R"(<design repetitions="10" order="sequential"/>)");
  CHECK(conditionsOf(a) != conditionsOf(planTrials(sequential, 1)));
}

TEST_CASE("Shuffled within blocks keeps each block's share of every condition") {
  const auto p = protocolWith(
      kThreeDepths + R"(<design repetitions="4" blocks="2" order="shuffled-within-blocks"/>)");
  const TrialPlan plan = planTrials(p, 5);
  REQUIRE(plan.trials.size() == 12);
  CHECK(plan.blockCount == 2);
  for (int block = 1; block <= 2; ++block) {
    std::map<std::size_t, int> counts;
    for (const PlannedTrial& t : plan.trials) {
      if (t.block == block) {
        ++counts[t.condition];
      }
    }
    CHECK(counts == std::map<std::size_t, int>{{0, 2}, {1, 2}, {2, 2}});
  }
  // Blocks are contiguous: the first six trials are block 1.
  for (std::size_t i = 0; i < 12; ++i) {
    CHECK(plan.trials[i].block == (i < 6 ? 1 : 2));
  }
}

TEST_CASE("Blocks by a factor hold one level of that factor each") {
  const auto p = protocolWith(
      kFourConditions +
      R"(<design repetitions="3" blockBy="rendering" order="shuffled-within-blocks"/>)");
  const TrialPlan plan = planTrials(p, 1);
  REQUIRE(plan.trials.size() == 12);
  for (const PlannedTrial& t : plan.trials) {
    const std::string& rendering = *plan.conditions[t.condition].level("rendering");
    CHECK(rendering == (t.block == 1 ? "xray" : "mip"));
  }
}

TEST_CASE("Latin-square order counterbalances conditions across subjects by subject number") {
  const auto p =
      protocolWith(kFourConditions + R"(<design repetitions="2" order="latin-square"/>)");
  // Subjects 1..4 run the four rows; condition c appears once at each block position.
  std::vector<std::vector<std::size_t>> orders;
  for (int subject = 1; subject <= 4; ++subject) {
    const TrialPlan plan = planTrials(p, subject);
    REQUIRE(plan.latinSquareRow == subject - 1);
    REQUIRE(plan.blockCount == 4);
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < plan.trials.size(); i += 2) {
      CHECK(plan.trials[i].condition == plan.trials[i + 1].condition); // a block is one condition
      CHECK(plan.trials[i].block == static_cast<int>(i / 2) + 1);
      order.push_back(plan.trials[i].condition);
    }
    std::set<std::size_t> distinct(order.begin(), order.end());
    CHECK(distinct.size() == 4);
    orders.push_back(order);
  }
  for (std::size_t position = 0; position < 4; ++position) {
    std::set<std::size_t> column;
    for (const auto& o : orders) {
      column.insert(o[position]);
    }
    CHECK(column.size() == 4);
  }
  // Williams row 0 for n = 4 is 0, 1, 3, 2 (0, 1, n−1, 2).
  CHECK(orders[0] == std::vector<std::size_t>{0, 1, 3, 2});
  // Subject 5 wraps around to row 0.
  CHECK(conditionsOf(planTrials(p, 5)) == conditionsOf(planTrials(p, 1)));
}

TEST_CASE("Williams squares put every item once per row and column and balance carry-over") {
  for (int n = 1; n <= 9; ++n) {
    const auto square = williamsSquare(n);
    const std::size_t rows =
        n % 2 == 0 ? static_cast<std::size_t>(n) : 2 * static_cast<std::size_t>(n);
    REQUIRE(square.size() == rows);
    std::map<std::pair<int, int>, int> pairs;
    for (std::size_t r = 0; r < rows; ++r) {
      std::set<int> row(square[r].begin(), square[r].end());
      CHECK(row.size() == static_cast<std::size_t>(n));
      CHECK(*row.begin() == 0);
      CHECK(*row.rbegin() == n - 1);
      for (int i = 0; i + 1 < n; ++i) {
        ++pairs[{square[r][static_cast<std::size_t>(i)],
                 square[r][static_cast<std::size_t>(i) + 1]}];
      }
    }
    // Columns within each square of n rows.
    for (std::size_t first = 0; first < rows; first += static_cast<std::size_t>(n)) {
      for (std::size_t c = 0; c < static_cast<std::size_t>(n); ++c) {
        std::set<int> column;
        for (std::size_t r = first; r < first + static_cast<std::size_t>(n); ++r) {
          column.insert(square[r][c]);
        }
        CHECK(column.size() == static_cast<std::size_t>(n));
      }
    }
    // First-order carry-over: every ordered pair of distinct items follows once (even n) or
    // twice (odd n, over both squares); n(n−1) ordered pairs in all.
    const int times = n % 2 == 0 ? 1 : 2;
    CHECK(pairs.size() == static_cast<std::size_t>(n * (n - 1)));
    for (const auto& [pair, count] : pairs) {
      CHECK(pair.first != pair.second);
      CHECK(count == times);
    }
  }
}

TEST_CASE("Practice trials come first in block 0 and show every condition once per cycle") {
  const auto p = protocolWith(kThreeDepths + R"(<design repetitions="2" order="sequential"/>
  <practice trials="7"/>)");
  const TrialPlan plan = planTrials(p, 1);
  REQUIRE(plan.trials.size() == 13);
  for (std::size_t i = 0; i < 7; ++i) {
    CHECK(plan.trials[i].practice);
    CHECK(plan.trials[i].block == 0);
    CHECK(plan.trials[i].seed == expectedTrialSeed(42, 1, i));
  }
  for (std::size_t cycle = 0; cycle < 2; ++cycle) {
    std::set<std::size_t> seen;
    for (std::size_t i = cycle * 3; i < cycle * 3 + 3; ++i) {
      seen.insert(plan.trials[i].condition);
    }
    CHECK(seen.size() == 3);
  }
  // Main trials keep their order after the practice and count on from index 7.
  CHECK(plan.trials[7].index == 7);
  CHECK(plan.trials[7].block == 1);
  CHECK_FALSE(plan.trials[7].practice);
  CHECK(plan.trials[7].seed == expectedTrialSeed(42, 1, 7));
}

TEST_CASE("Breaks fall every N main trials and between blocks") {
  const auto p =
      protocolWith(kThreeDepths + R"(<design repetitions="4" blocks="2" order="sequential"/>
  <practice trials="2"/>
  <screens><break everyTrials="5" betweenBlocks="true" text="Rest."/></screens>)");
  const TrialPlan plan = planTrials(p, 1);
  std::vector<std::size_t> breaks;
  for (const PlannedTrial& t : plan.trials) {
    if (t.breakBefore) {
      breaks.push_back(t.index);
    }
  }
  // Main trials are indices 2..13; main trial m has index m + 2. Breaks before m = 5, 10
  // (every 5) and m = 6 (block 2 starts).
  CHECK(breaks == std::vector<std::size_t>{7, 8, 12});
}

TEST_CASE("Exposure durations become whole frames at the display's rate") {
  CHECK(exposureFrames(1000, 60).frames == 60);
  CHECK(exposureFrames(1000, 60).shownMs == Approx(1000.0));
  CHECK(exposureFrames(25, 60).frames == 2); // 1.5 frames round away from zero
  CHECK(exposureFrames(40, 60).frames == 2); // 2.4 frames
  CHECK(exposureFrames(40, 60).shownMs == Approx(2000.0 / 60.0));
  CHECK_THROWS_WITH(exposureFrames(5, 60),
                    "exposure 5 ms is less than one frame at 60 Hz (16.67 ms)");
  // The seed light field: 75 Hz framelets, 6 per 3D frame → 12.5 3D frames per second.
  const auto lf =
      protocolWith(R"(<design repetitions="1" order="sequential"/>)", "holovizio-96.xml");
  const TrialPlan plan = planTrials(lf, 1);
  CHECK(plan.exposure.refreshHz == Approx(12.5));
  CHECK(plan.exposure.frames == 13); // 12.5 frames, rounded away from zero
  CHECK(plan.exposure.shownMs == Approx(1040.0));
}

TEST_CASE("Subject numbers come from the id's trailing digits") {
  CHECK(subjectNumberFromId("7") == 7);
  CHECK(subjectNumberFromId("S07") == 7);
  CHECK(subjectNumberFromId("p2-12") == 12);
  CHECK_THROWS_WITH(subjectNumberFromId("anna"),
                    "subject id 'anna' has no number (needed for counterbalancing and seeding)");
  CHECK_THROWS_WITH(subjectNumberFromId("S00"),
                    "subject id 'S00': the subject number must be >= 1");
}

TEST_CASE("Adaptive tracks alternate round robin until each track's trials are used up") {
  const auto p = protocolWith(R"(<adaptive interleave="alternate">
    <staircase id="a" parameter="depthMm" start="50" up="1" down="3" stepSizes="5" min="1" max="100" maxTrials="3" thresholdReversals="2"/>
    <quest id="b" parameter="depthMm" startLevel="20" startSdLog10="0.5" gamma="0.5" min="1" max="100" maxTrials="2"/>
  </adaptive>
  <practice trials="1" level="80"/>)");
  const TrialPlan plan = planTrials(p, 1);
  REQUIRE(plan.trials.size() == 6);
  CHECK(plan.trials[0].practice);
  CHECK(plan.trials[0].fixedLevel == 80.0);
  CHECK_FALSE(plan.trials[0].track.has_value());
  std::vector<std::size_t> tracks;
  for (std::size_t i = 1; i < 6; ++i) {
    tracks.push_back(*plan.trials[i].track);
  }
  CHECK(tracks == std::vector<std::size_t>{0, 1, 0, 1, 0});
}

TEST_CASE("Randomly interleaved tracks keep each track's trial count") {
  const auto p = protocolWith(R"(<adaptive interleave="random">
    <staircase id="a" parameter="depthMm" start="50" up="1" down="2" stepSizes="5" min="1" max="100" maxTrials="20" thresholdReversals="2"/>
    <staircase id="b" parameter="depthMm" start="10" up="1" down="2" stepSizes="5" min="1" max="100" maxTrials="20" thresholdReversals="2"/>
  </adaptive>)");
  const TrialPlan plan = planTrials(p, 1);
  REQUIRE(plan.trials.size() == 40);
  int a = 0;
  std::vector<std::size_t> order;
  for (const PlannedTrial& t : plan.trials) {
    a += *t.track == 0 ? 1 : 0;
    order.push_back(*t.track);
  }
  CHECK(a == 20);
  std::vector<std::size_t> blocked(20, 0);
  blocked.insert(blocked.end(), 20, 1);
  CHECK(order != blocked);
}
