#include "depthcue/analysis/psychometric.hpp"
#include "depthcue/core/error.hpp"
#include "depthcue/core/random.hpp"
#include "depthcue/experiments/quest.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace depthcue;
using namespace depthcue::experiments;

namespace {

protocols::QuestDefinition quest(double startLevel, double sd, int maxTrials) {
  protocols::QuestDefinition d;
  d.id = "q";
  d.parameter = "depthMm";
  d.startLevel = startLevel;
  d.startSdLog10 = sd;
  d.gamma = 0.5;
  d.min = 0.01;
  d.max = 1000;
  d.maxTrials = maxTrials;
  return d;
}

} // namespace

TEST_CASE("QUEST's psychometric function passes pThreshold at the threshold") {
  const Quest q(quest(10, 0.5, 10));
  CHECK(q.pCorrect(1.0, 1.0) == Approx(0.82).epsilon(1e-12));
  // Far below threshold only guesses remain: δγ + (1 − δ)γ = γ.
  CHECK(q.pCorrect(-3.0, 1.0) == Approx(0.5).epsilon(1e-9));
  // Far above: 1 − δ + δγ.
  CHECK(q.pCorrect(4.0, 1.0) == Approx(1.0 - 0.01 + 0.005).epsilon(1e-12));
}

TEST_CASE("QUEST starts at its prior and its placements agree on a symmetric posterior") {
  const Quest q(quest(20, 0.4, 10));
  CHECK(q.meanLog10() == Approx(std::log10(20.0)).margin(1e-12));
  CHECK(q.modeLog10() == Approx(std::log10(20.0)).margin(1e-12));
  CHECK(q.quantileLog10(0.5) == Approx(std::log10(20.0)).margin(0.011)); // one grain
  CHECK(q.level() == Approx(20.0).epsilon(1e-9));
  // A Gaussian prior truncated at ±2.5 log units (6.25 SDs) keeps its SD.
  CHECK(q.sdLog10() == Approx(0.4).epsilon(1e-4));
}

TEST_CASE("QUEST converges on a simulated observer's 82 % point") {
  // Observer: Weibull, α = 8, β = 3.5, guess 0.5, no lapse:
  // 0.82 = 0.5 + 0.5 (1 − exp(−(x/8)^3.5)) → x = 8 · (−ln 0.36)^(1/3.5) = 8.0491.
  const double target = 8.0 * std::pow(-std::log(0.36), 1.0 / 3.5);
  REQUIRE(analysis::psychometricValue(analysis::PsychometricShape::Weibull, target, 8, 3.5, 0.5,
                                      0) == Approx(0.82).epsilon(1e-12));
  Random rng(11);
  double sumLog = 0.0;
  const int runs = 30;
  for (int run = 0; run < runs; ++run) {
    Quest q(quest(30, 0.5, 120)); // a prior guess 0.57 log units too high
    while (!q.finished()) {
      const double level = q.level();
      q.record(level, rng.chance(analysis::psychometricValue(analysis::PsychometricShape::Weibull,
                                                             level, 8, 3.5, 0.5, 0)));
    }
    CHECK(q.sdLog10() < 0.1);
    sumLog += std::log10(q.threshold());
  }
  // The single-run SD after 120 trials is ~0.05 log units; 30 runs: the mean's SE ~0.01.
  CHECK(sumLog / runs == Approx(std::log10(target)).margin(0.04));
}

TEST_CASE("QUEST's state round-trips through text with the posterior bit for bit") {
  Random rng(5);
  Quest q(quest(10, 0.5, 50));
  for (int i = 0; i < 17; ++i) {
    q.record(q.level() * (i % 3 == 0 ? 1.37 : 1.0), rng.chance(0.8));
  }
  const std::string state = q.serialize();
  const Quest r = Quest::restore(q.definition(), state);
  CHECK(r.posterior() == q.posterior());
  CHECK(r.level() == q.level());
  CHECK(r.trials() == 17);
  CHECK(r.serialize() == state);
  CHECK_THROWS_WITH(Quest::restore(q.definition(), "quest/1;-2:1;"),
                    "QUEST 'q' state: level -2 is not > 0");
  CHECK_THROWS_WITH(Quest::restore(q.definition(), "staircase/1;"),
                    "QUEST state 'staircase/1;' does not start with 'quest/1;'");
}

TEST_CASE("QUEST refuses answers after its last trial") {
  Quest q(quest(10, 0.5, 1));
  q.record(10, true);
  CHECK(q.finished());
  CHECK_THROWS_WITH(q.record(10, true), "QUEST 'q' has finished; no more answers");
}
