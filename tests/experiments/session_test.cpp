#include "depthcue/analysis/psychometric.hpp"
#include "depthcue/core/random.hpp"
#include "depthcue/experiments/controller.hpp"
#include "depthcue/experiments/model_observer.hpp"
#include "depthcue/experiments/session.hpp"
#include "depthcue/experiments/trial_plan.hpp"
#include "depthcue/results/csv_reader.hpp"
#include "depthcue/results/session_writer.hpp"
#include "session_fixtures.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

using namespace depthcue;
using namespace depthcue::experiments;
namespace fs = std::filesystem;

namespace {

struct TempDir : depthcue::test::SmallMonitorDir {
  explicit TempDir(const std::string& name) : SmallMonitorDir("session", name, 96, 54) {}
};

protocols::Protocol protocolIn(const TempDir& dir, const std::string& design,
                               const std::string& name = "p.xml") {
  const std::string xml = R"(<depthcue-protocol version="1" name="t">
  <experiment controller="depth-discrimination">
    <parameter name="baseSizeMm" value="40"/>
  </experiment>
  <display file="small.xml"/>
)" + design + R"(
  <exposure durationMs="33" after="black"/>
  <responses>
    <key response="left" key="Left"/>
    <key response="right" key="Right"/>
  </responses>
  <seed value="42"/>
  <model-observer display="monitor-2d" seed="5">
    <psychometric shape="gauss" mu="25" sigma="10" guess="0.5" lapse="0"/>
    <reaction-time distribution="log-normal" medianMs="900" spread="0.3"/>
  </model-observer>
</depthcue-protocol>
)";
  std::ofstream(dir.path / name) << xml;
  return protocols::loadProtocol(dir.path / name);
}

// Stops the session (answers nullopt) when trial `stopAt` comes.
class StoppingObserver final : public Observer {
public:
  StoppingObserver(Observer& inner, std::size_t stopAt) : inner_(inner), stopAt_(stopAt) {}
  std::string description() const override { return inner_.description(); }
  void showScreen(ScreenKind kind, std::string_view text) override {
    inner_.showScreen(kind, text);
  }
  std::optional<Answer> answer(const ObserverQuestion& q) override {
    if (q.spec.trialIndex == stopAt_) {
      return std::nullopt;
    }
    return inner_.answer(q);
  }

private:
  Observer& inner_;
  std::size_t stopAt_;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Rows without the columns that hold wall-clock times.
std::vector<std::vector<std::string>> timeless(const fs::path& file) {
  const results::SessionFileContents c = results::readSessionFile(file);
  std::vector<std::vector<std::string>> rows;
  for (const auto& row : c.rows) {
    std::vector<std::string> kept;
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (c.header[i] != "render_ms" && c.header[i] != "started_utc") {
        kept.push_back(row[i]);
      }
    }
    rows.push_back(kept);
  }
  return rows;
}

const std::string kStaircase = R"(  <adaptive interleave="alternate">
    <staircase id="a" parameter="depthMm" start="60" up="1" down="2" stepSizes="8 4 2" min="1" max="100" maxTrials="12" thresholdReversals="2"/>
    <staircase id="b" parameter="depthMm" start="5" up="1" down="2" stepSizes="8 4 2" min="1" max="100" maxTrials="12" thresholdReversals="2"/>
  </adaptive>)";

} // namespace

TEST_CASE("the analysis recovers the model observer's threshold from a session", "[gl]") {
  TempDir dir("fit");
  std::string levels;
  for (int d = 5; d <= 60; d += 5) {
    levels += "<level value=\"" + std::to_string(d) + "\"/>";
  }
  const auto protocol = protocolIn(dir, "  <conditions><factor name=\"depthMm\">" + levels +
                                            "</factor></conditions>\n"
                                            "  <design repetitions=\"25\" order=\"shuffled\"/>");
  const auto controller = makeController("depth-discrimination");
  controller->configure(protocol);
  ModelObserver observer(protocol, protocols::DisplayKind::Monitor2d, "S03");
  SessionOptions options;
  options.subjectId = "S03";
  options.outDir = dir.path / "out";
  const SessionResult result = runSession(protocol, *controller, observer, options);
  REQUIRE(result.rowsWritten == 300);

  const results::Table table = results::readCsvFile(result.resultsFile);
  const std::size_t cLevel = table.columnIndex("stimulus_level");
  const std::size_t cCorrect = table.columnIndex("correct");
  std::vector<double> x;
  std::vector<int> k;
  for (std::size_t r = 0; r < table.rowCount(); ++r) {
    x.push_back(*table.number(r, cLevel));
    k.push_back(static_cast<int>(*table.number(r, cCorrect)));
  }
  const auto counts = analysis::countTrials(x, k);
  REQUIRE(counts.size() == 12);
  analysis::PsychometricOptions fitOptions;
  fitOptions.guess = 0.5;
  const analysis::PsychometricFit fit = analysis::fitPsychometric(counts, fitOptions);
  REQUIRE(fit.converged);

  // The statistical error of (mu, sigma) at the true values: the inverse of the Fisher
  // information sum_i n_i g g^T / (p (1 - p)), g = d psi / d(mu, sigma).
  const double mu = 25.0;
  const double sigma = 10.0;
  double imm = 0.0, ims = 0.0, iss = 0.0;
  for (const auto& c : counts) {
    const double z = (c.level - mu) / sigma;
    const double p = 0.5 + 0.5 * 0.5 * std::erfc(-z / std::sqrt(2.0));
    const double density = std::exp(-0.5 * z * z) / std::sqrt(2.0 * M_PI);
    const double gm = -0.5 * density / sigma;
    const double gs = -0.5 * density * z / sigma;
    const double w = static_cast<double>(c.total) / (p * (1.0 - p));
    imm += w * gm * gm;
    ims += w * gm * gs;
    iss += w * gs * gs;
  }
  const double det = imm * iss - ims * ims;
  const double seMu = std::sqrt(iss / det);
  const double seSigma = std::sqrt(imm / det);
  INFO("fit mu " << fit.mu << " (SE " << seMu << "), sigma " << fit.sigma << " (SE " << seSigma
                 << ")");
  CHECK(seMu < 3.0); // the design is informative enough for the check to mean something
  CHECK(std::abs(fit.mu - mu) < 3.0 * seMu);
  CHECK(std::abs(fit.sigma - sigma) < 3.0 * seSigma);
}

TEST_CASE("a trial re-rendered alone has the digest and seed of its session row", "[gl]") {
  TempDir dir("digest");
  const auto protocol = protocolIn(
      dir, "  <conditions><factor name=\"depthMm\"><level value=\"50\"/><level value=\"7.5\"/>"
           "</factor></conditions>\n  <design repetitions=\"3\" order=\"shuffled\"/>");
  const auto controller = makeController("depth-discrimination");
  controller->configure(protocol);
  ModelObserver observer(protocol, protocols::DisplayKind::Monitor2d, "S11");
  SessionOptions options;
  options.subjectId = "S11";
  options.outDir = dir.path / "out";
  const SessionResult result = runSession(protocol, *controller, observer, options);
  const results::Table table = results::readCsvFile(result.resultsFile);
  REQUIRE(table.rowCount() == 6);

  // Another controller and plan, built from nothing but the protocol and the subject.
  const auto fresh = makeController("depth-discrimination");
  fresh->configure(protocols::loadProtocol(dir.path / "p.xml"));
  const TrialPlan plan = planTrials(protocol, 11);
  const std::uint64_t sessionSeed = deriveStreamSeed(42, 11);
  for (std::size_t r = 0; r < table.rowCount(); ++r) {
    const std::size_t index =
        static_cast<std::size_t>(*table.number(r, table.columnIndex("trial")));
    CHECK(table.cell(r, table.columnIndex("trial_seed")) ==
          std::to_string(deriveTrialSeed(sessionSeed, index)));
    const RegeneratedTrial alone = regenerateTrial(*fresh, plan, plan.trials[index], std::nullopt);
    CHECK(table.cell(r, table.columnIndex("stimulus_digest")) == alone.digest);
    CHECK(table.cell(r, table.columnIndex("expected")) == alone.prepared.expected);
  }
  const std::string sidecar = slurp(result.sidecarFile);
  CHECK(sidecar.find("\"status\": \"complete\"") != std::string::npos);
  CHECK(sidecar.find("\"trials_completed\": 6") != std::string::npos);
  CHECK(sidecar.find("\"session_seed\": \"" + std::to_string(sessionSeed) + "\"") !=
        std::string::npos);
}

TEST_CASE("an aborted staircase session resumes to the rows of an uninterrupted one", "[gl]") {
  TempDir dir("resume");
  const auto protocol = protocolIn(dir, kStaircase);
  const auto controller = makeController("depth-discrimination");
  controller->configure(protocol);

  ModelObserver whole(protocol, protocols::DisplayKind::Monitor2d, "S02");
  SessionOptions options;
  options.subjectId = "S02";
  options.outDir = dir.path / "whole";
  const SessionResult reference = runSession(protocol, *controller, whole, options);
  REQUIRE(reference.rowsWritten == 24);

  ModelObserver model(protocol, protocols::DisplayKind::Monitor2d, "S02");
  StoppingObserver stopping(model, 9);
  options.outDir = dir.path / "parts";
  const SessionResult first = runSession(protocol, *controller, stopping, options);
  CHECK(first.aborted);
  CHECK(first.rowsWritten == 9);
  CHECK(slurp(first.sidecarFile).find("\"status\": \"aborted\"") != std::string::npos);

  SessionOptions resume = options;
  resume.resumeFile = first.resultsFile;
  ModelObserver again(protocol, protocols::DisplayKind::Monitor2d, "S02");
  const SessionResult second = runSession(protocol, *controller, again, resume);
  CHECK(second.resultsFile == first.resultsFile);
  CHECK(second.rowsResumed == 9);
  CHECK(second.rowsWritten == 15);
  CHECK(timeless(second.resultsFile) == timeless(reference.resultsFile));
  const std::string sidecar = slurp(second.sidecarFile);
  CHECK(sidecar.find("\"status\": \"complete\"") != std::string::npos);
  CHECK(sidecar.find("\"resumed_utc\": [\"") != std::string::npos);

  SECTION("a resume by another subject is refused") {
    ModelObserver other(protocol, protocols::DisplayKind::Monitor2d, "S05");
    SessionOptions wrong = resume;
    wrong.subjectId = "S05";
    CHECK_THROWS_WITH(runSession(protocol, *controller, other, wrong),
                      first.resultsFile.string() + ":2: the session is subject 'S02', not 'S05'");
  }
  SECTION("a resume with an edited protocol is refused") {
    const auto edited = protocolIn(dir, kStaircase + "\n  <!-- edited -->", "p2.xml");
    const auto c2 = makeController("depth-discrimination");
    c2->configure(edited);
    ModelObserver o2(edited, protocols::DisplayKind::Monitor2d, "S02");
    try {
      runSession(edited, *c2, o2, resume);
      FAIL("resumed with another protocol");
    } catch (const InputError& e) {
      CHECK(std::string(e.what()).find(":2: written by a protocol with SHA-256 " +
                                       protocol.sha256() + "; this protocol's is " +
                                       edited.sha256()) != std::string::npos);
    }
  }
}

TEST_CASE("a staircase that has stopped gives no more trials, and its seeds stay reserved",
          "[gl]") {
  TempDir dir("stop");
  const auto protocol = protocolIn(dir, R"(  <adaptive interleave="alternate">
    <staircase id="a" parameter="depthMm" start="60" up="1" down="1" stepSizes="10" min="1" max="100" stopReversals="2" maxTrials="20" thresholdReversals="2"/>
  </adaptive>)");
  const auto controller = makeController("depth-discrimination");
  controller->configure(protocol);
  ModelObserver observer(protocol, protocols::DisplayKind::Monitor2d, "S01");
  SessionOptions options;
  options.subjectId = "S01";
  options.outDir = dir.path / "out";
  const SessionResult result = runSession(protocol, *controller, observer, options);
  CHECK(result.rowsWritten + result.skippedTrials == 20);
  REQUIRE(result.skippedTrials > 0);
  // Replay the levels: a 1-up-1-down staircase reverses where the step direction changes; it
  // stops with the answer that makes the second reversal, i.e. the last row.
  const results::Table t = results::readCsvFile(result.resultsFile);
  std::vector<double> levels;
  for (std::size_t r = 0; r < t.rowCount(); ++r) {
    levels.push_back(*t.number(r, t.columnIndex("stimulus_level")));
    CHECK(t.cell(r, t.columnIndex("trial")) == std::to_string(r)); // trials 0.. in order
  }
  const double last = *t.number(t.rowCount() - 1, t.columnIndex("correct"));
  levels.push_back(levels.back() + (last == 1.0 ? -10.0 : 10.0)); // the step after the last
  int reversals = 0;
  for (std::size_t i = 2; i < levels.size(); ++i) {
    const bool down = levels[i] < levels[i - 1];
    const bool wasDown = levels[i - 1] < levels[i - 2];
    reversals += down != wasDown ? 1 : 0;
  }
  CHECK(reversals == 2);
}
