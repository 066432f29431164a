#include "protocol_fixture.hpp"

#include "depthcue/analysis/psychometric.hpp"
#include "depthcue/core/error.hpp"
#include "depthcue/core/random.hpp"
#include "depthcue/experiments/adaptive_tracks.hpp"
#include "depthcue/experiments/staircase.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace depthcue;
using namespace depthcue::experiments;

namespace {

protocols::StaircaseDefinition rule(int up, int down, std::vector<double> steps, double start,
                                    double min, double max, int maxTrials, int k) {
  protocols::StaircaseDefinition d;
  d.id = "s";
  d.parameter = "depthMm";
  d.up = up;
  d.down = down;
  d.stepSizes = std::move(steps);
  d.start = start;
  d.min = min;
  d.max = max;
  d.maxTrials = maxTrials;
  d.thresholdReversals = k;
  return d;
}

} // namespace

TEST_CASE("A 1-up-2-down staircase steps, reverses and shrinks its step as written by hand") {
  Staircase s(rule(1, 2, {4, 2, 1}, 10, 0, 20, 100, 2));
  s.record(true);
  CHECK(s.level() == 10); // one correct is not yet a run of two
  s.record(true);
  CHECK(s.level() == 6); // down by the first step
  s.record(false);
  CHECK(s.level() == 8); // up: a reversal at 6, the step shrinks to 2
  CHECK(s.reversals() == 1);
  CHECK_FALSE(s.threshold().has_value());
  s.record(false);
  CHECK(s.level() == 10); // same direction: no reversal
  s.record(true);
  s.record(true);
  CHECK(s.level() == 9); // a reversal at 10, step 1
  CHECK(s.reversalLevels() == std::vector<double>{6, 10});
  REQUIRE(s.threshold().has_value());
  CHECK(*s.threshold() == 8.0);
}

TEST_CASE("A staircase keeps its level inside its bounds and stops after its reversals") {
  auto d = rule(1, 1, {5}, 3, 1, 20, 100, 1);
  d.stopReversals = 2;
  Staircase s(d);
  s.record(true);
  CHECK(s.level() == 1); // 3 − 5 clamped to the minimum
  s.record(false);
  CHECK(s.level() == 6);
  CHECK_FALSE(s.finished());
  s.record(true);
  CHECK(s.reversals() == 2);
  CHECK(s.finished());
  CHECK_THROWS_WITH(s.record(true), "staircase 's' has finished; no more answers");
}

TEST_CASE("A log-scale staircase multiplies the level by powers of ten") {
  auto d = rule(1, 1, {0.1}, 10, 0.1, 100, 10, 1);
  d.scale = protocols::StepScale::Log10;
  Staircase s(d);
  s.record(true);
  CHECK(s.level() == Approx(10.0 / std::pow(10.0, 0.1)));
  s.record(false);
  CHECK(s.level() == Approx(10.0));
  // Geometric mean of the reversal levels.
  CHECK(*s.threshold() == Approx(10.0 / std::pow(10.0, 0.1)));
}

TEST_CASE("1-up-3-down staircase converges near the 79.4 % point of a simulated observer") {
  // Observer: P(correct | d) = 0.5 + 0.5 Φ((d − 20) / 10). The 1-up-3-down rule targets
  // P = 0.5^(1/3) = 0.7937 (Levitt 1971), i.e. Φ(z) = 0.5874, z = 0.220865 (inverse normal,
  // computed outside this program), so d = 22.0865.
  const double target = 20.0 + 10.0 * 0.220864556053046;
  CHECK(analysis::psychometricValue(analysis::PsychometricShape::Gauss, target, 20, 10, 0.5, 0) ==
        Approx(std::pow(0.5, 1.0 / 3.0)).epsilon(1e-9));
  Random rng(2024);
  double sum = 0.0;
  const int runs = 40;
  for (int run = 0; run < runs; ++run) {
    Staircase s(rule(1, 3, {4, 2, 1}, 60, 0, 100, 400, 16));
    while (!s.finished()) {
      const double p = analysis::psychometricValue(analysis::PsychometricShape::Gauss, s.level(),
                                                   20, 10, 0.5, 0);
      s.record(rng.chance(p));
    }
    REQUIRE(s.threshold().has_value());
    sum += *s.threshold();
  }
  // 40 runs × 16 reversals: the standard error of the mean is ~0.4 (the single-run spread is
  // ~2.5 here); 1.5 is about four standard errors.
  CHECK(sum / runs == Approx(target).margin(1.5));
}

TEST_CASE("A staircase's state round-trips through text exactly") {
  Random rng(7);
  Staircase s(rule(1, 3, {4, 2, 1}, 50, 0, 100, 60, 4));
  for (int i = 0; i < 23; ++i) {
    s.record(rng.chance(0.7));
  }
  const std::string state = s.serialize();
  CHECK(state.rfind("staircase/1;", 0) == 0);
  Staircase r = Staircase::restore(s.definition(), state);
  CHECK(r.serialize() == state);
  CHECK(r.level() == s.level());
  CHECK(r.reversalLevels() == s.reversalLevels());
  CHECK(r.threshold() == s.threshold());
  // Both continue identically.
  for (int i = 0; i < 20; ++i) {
    const bool answer = rng.chance(0.7);
    s.record(answer);
    r.record(answer);
    CHECK(r.level() == s.level());
  }
}

TEST_CASE("A malformed or inconsistent staircase state is rejected with its reason") {
  const auto d = rule(1, 1, {5}, 50, 0, 100, 10, 1);
  CHECK_THROWS_WITH(Staircase::restore(d, "quest/1;"),
                    "staircase state 'quest/1;' does not start with 'staircase/1;'");
  CHECK_THROWS_WITH(Staircase::restore(d, "staircase/1;50:1"),
                    "staircase state: entry '50:1' is not terminated by ';'");
  CHECK_THROWS_WITH(Staircase::restore(d, "staircase/1;50:yes;"),
                    "staircase state: entry '50:yes' is not <level>:<0|1>");
  CHECK_THROWS_WITH(Staircase::restore(d, "staircase/1;50:1;50:1;"),
                    "staircase 's' state: answer 2 was given at level 50, but replaying the "
                    "answers gives 45");
}

TEST_CASE("Interleaved tracks serialise and restore together") {
  const auto p = test::protocolWith(R"(<adaptive interleave="alternate">
    <staircase id="near" parameter="depthMm" start="50" up="1" down="3" stepSizes="5" min="1" max="100" maxTrials="30" thresholdReversals="2"/>
    <quest id="far" parameter="depthMm" startLevel="20" startSdLog10="0.5" gamma="0.5" min="1" max="100" maxTrials="30"/>
  </adaptive>)");
  AdaptiveTracks tracks(p);
  REQUIRE(tracks.size() == 2);
  Random rng(3);
  for (int i = 0; i < 10; ++i) {
    tracks.record(static_cast<std::size_t>(i % 2), rng.chance(0.75));
  }
  const std::string state = tracks.serialize();
  CHECK(state.find("near=staircase/1;") == 0);
  CHECK(state.find("|far=quest/1;") != std::string::npos);
  AdaptiveTracks restored(p);
  restored.restore(state);
  CHECK(restored.serialize() == state);
  CHECK(restored.level(0) == tracks.level(0));
  CHECK(restored.level(1) == tracks.level(1));
  CHECK(restored.quest(1)->posterior() == tracks.quest(1)->posterior());
  // Bare messages: a caller that knows where the state came from adds the place (a resumed
  // session: "FILE:LINE: column 'adaptive_state': ...").
  CHECK_THROWS_WITH(restored.restore("near=staircase/1;"), "track 'far' is missing");
  CHECK_THROWS_WITH(restored.restore("nearby=staircase/1;"), "unknown track 'nearby'");
  CHECK_THROWS_WITH(restored.restore("near"), "'near' is not <track id>=<state>");
}
