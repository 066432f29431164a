// depthcue's QUEST against Psychtoolbox-3's, replaying one recorded sequence of (level,
// answer) pairs: data/psychtoolbox_quest/make_quest_fixture.m wrote QuestMean, QuestSd,
// QuestMode and QuestQuantile after every trial (Octave, Debian's octave-psychtoolbox-3).
#include "depthcue/core/parse_number.hpp"
#include "depthcue/experiments/quest.hpp"
#include "depthcue/results/csv_reader.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

using namespace depthcue;
using namespace depthcue::experiments;

namespace {

const std::filesystem::path kFixtureDir =
    std::filesystem::path(DEPTHCUE_SOURCE_DIR) / "tests/experiments/data/psychtoolbox_quest";

// The script's QuestCreate(log10(15), 0.5, 0.82, 3.5, 0.01, 0.5, 0.01, 5).
protocols::QuestDefinition scriptDefinition() {
  protocols::QuestDefinition d;
  d.id = "ptb";
  d.parameter = "depthMm";
  d.startLevel = 15.0;
  d.startSdLog10 = 0.5;
  d.beta = 3.5;
  d.delta = 0.01;
  d.gamma = 0.5;
  d.pThreshold = 0.82;
  d.grainLog10 = 0.01;
  d.rangeLog10 = 5.0;
  d.min = 1e-3;
  d.max = 1e6;
  d.maxTrials = 40;
  return d;
}

double number(const results::Table& t, std::size_t row, const char* column) {
  const auto value = parseDouble(t.cell(row, t.columnIndex(column)));
  REQUIRE(value);
  return *value;
}

// The largest difference, over every trial and every summary, between depthcue and the file.
struct Replay {
  double mean = 0.0, sd = 0.0, mode = 0.0, quantiles = 0.0;
  std::size_t trials = 0;
};

Replay replay(const std::filesystem::path& file) {
  const results::Table t = results::readCsvFile(file);
  REQUIRE(t.rowCount() == 41);
  Quest q(scriptDefinition());
  Replay worst;
  const double tGuess = std::log10(15.0);
  for (std::size_t r = 0; r < t.rowCount(); ++r) {
    if (r > 0) {
      // On the grid: the script's level index k is the level tGuess + k·grain.
      const double xLog10 = tGuess + number(t, r, "level_grid_index") * 0.01;
      q.record(std::pow(10.0, xLog10), number(t, r, "answer") == 1.0);
      ++worst.trials;
    }
    worst.mean = std::max(worst.mean, std::abs(q.meanLog10() - number(t, r, "mean_log10")));
    worst.sd = std::max(worst.sd, std::abs(q.sdLog10() - number(t, r, "sd_log10")));
    worst.mode = std::max(worst.mode, std::abs(q.modeLog10() - number(t, r, "mode_log10")));
    for (const auto& [p, column] : {std::pair{0.025, "q025_log10"}, std::pair{0.5, "q50_log10"},
                                    std::pair{0.975, "q975_log10"}}) {
      worst.quantiles =
          std::max(worst.quantiles, std::abs(q.quantileLog10(p) - number(t, r, column)));
    }
  }
  return worst;
}

} // namespace

TEST_CASE("QUEST's posterior mean, SD, mode and quantiles equal Psychtoolbox's after every trial") {
  // Psychtoolbox with the psychometric function's offset in closed form, as depthcue has it:
  // what is left to differ is the posterior arithmetic.
  const Replay r = replay(kFixtureDir / "quest_exact_eps.csv");
  INFO("max |difference| in log10: mean " << r.mean << ", sd " << r.sd << ", mode " << r.mode
                                          << ", quantiles " << r.quantiles);
  CHECK(r.trials == 40);
  CHECK(r.mean < 1e-9);
  CHECK(r.sd < 1e-9);
  CHECK(r.mode < 1e-9);
  CHECK(r.quantiles < 1e-9); // the interpolated quantile, not the next grid point
}

TEST_CASE("Psychtoolbox as shipped differs from depthcue by its interpolated threshold offset") {
  // QuestRecompute finds the offset by linear interpolation on the grid, 4.1e-6 log10 from
  // the closed form for these parameters; the posterior shifts by about as much, no more.
  const Replay r = replay(kFixtureDir / "quest_stock.csv");
  INFO("max |difference| in log10: mean " << r.mean << ", sd " << r.sd << ", quantiles "
                                          << r.quantiles);
  CHECK(r.mean < 1e-5);
  CHECK(r.quantiles < 1e-5);
  CHECK(r.sd < 1e-5);
  CHECK(r.mean > 1e-9); // the files do differ: the offset is not the closed form's
}
