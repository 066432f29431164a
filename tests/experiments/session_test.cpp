#include "depthcue/analysis/psychometric.hpp"
#include "depthcue/core/random.hpp"
#include "depthcue/experiments/adaptive_tracks.hpp"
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
  CHECK(depthcue::test::timelessRows(second.resultsFile) ==
        depthcue::test::timelessRows(reference.resultsFile));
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

namespace {

// A session of kStaircase for S02 stopped before trial `stopAt`: its file and its sidecar.
SessionResult stoppedSession(const protocols::Protocol& protocol, const Controller& controller,
                             const fs::path& outDir, std::size_t stopAt) {
  ModelObserver model(protocol, protocols::DisplayKind::Monitor2d, "S02");
  StoppingObserver stopping(model, stopAt);
  SessionOptions options;
  options.subjectId = "S02";
  options.outDir = outDir;
  return runSession(protocol, controller, stopping, options);
}

// Options that resume `first` as its subject, S02.
SessionOptions resumeOf(const SessionResult& first) {
  SessionOptions options;
  options.subjectId = "S02";
  options.resumeFile = first.resultsFile;
  return options;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    out.push_back(line);
  }
  return out;
}

// The 1-based number of the first line of `text` that contains `needle` (0: none).
std::size_t lineWith(const std::string& text, const std::string& needle) {
  const std::vector<std::string> all = lines(text);
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (all[i].find(needle) != std::string::npos) {
      return i + 1;
    }
  }
  return 0;
}

void spit(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
}

} // namespace

TEST_CASE("a refused resume leaves the file byte for byte as it was, torn tail included", "[gl]") {
  TempDir dir("refused");
  const auto protocol = protocolIn(dir, kStaircase);
  const auto controller = makeController("depth-discrimination");
  controller->configure(protocol);
  const SessionResult first = stoppedSession(protocol, *controller, dir.path / "out", 4);
  REQUIRE(first.rowsWritten == 4);
  // A torn record, as a kill in the middle of a write would leave it.
  const std::string torn = slurp(first.resultsFile) + "S02,S02,p.xml,abc";
  spit(first.resultsFile, torn);

  ModelObserver other(protocol, protocols::DisplayKind::Monitor2d, "S05");
  SessionOptions wrong;
  wrong.subjectId = "S05";
  wrong.resumeFile = first.resultsFile;
  CHECK_THROWS_WITH(runSession(protocol, *controller, other, wrong),
                    first.resultsFile.string() + ":2: the session is subject 'S02', not 'S05'");
  CHECK(slurp(first.resultsFile) == torn);
}

TEST_CASE("a resume on a display file edited under the same name is refused", "[gl]") {
  TempDir dir("display-edit");
  const auto protocol = protocolIn(dir, kStaircase);
  const auto controller = makeController("depth-discrimination");
  controller->configure(protocol);
  const SessionResult first = stoppedSession(protocol, *controller, dir.path / "out", 3);
  const std::string before = slurp(first.resultsFile);

  // Same name, same refresh rate, other bytes (a viewing distance changed in place).
  std::string displayXml = slurp(dir.path / "small.xml");
  const std::string from = "distanceMm=\"600\"";
  REQUIRE(displayXml.find(from) != std::string::npos);
  displayXml.replace(displayXml.find(from), from.size(), "distanceMm=\"700\"");
  spit(dir.path / "small.xml", displayXml);
  const auto edited = protocols::loadProtocol(dir.path / "p.xml");
  REQUIRE(edited.display().name() == protocol.display().name());
  REQUIRE(edited.sha256() == protocol.sha256());
  const auto c2 = makeController("depth-discrimination");
  c2->configure(edited);

  ModelObserver again(edited, protocols::DisplayKind::Monitor2d, "S02");
  const SessionOptions resume = resumeOf(first);
  const std::string sidecar = slurp(first.sidecarFile);
  const std::size_t line = lineWith(sidecar, "\"display_sha256\"");
  REQUIRE(line > 0);
  CHECK_THROWS_WITH(runSession(edited, *c2, again, resume),
                    first.sidecarFile.string() + ":" + std::to_string(line) +
                        ": the session ran on a display file with SHA-256 " +
                        protocol.displaySha256() + "; " + edited.displayFile().string() + " has " +
                        edited.displaySha256() +
                        " (resume with the display file the session started with)");
  CHECK(slurp(first.resultsFile) == before);
}

TEST_CASE("a resumed file whose adaptive state does not parse is refused at its row and column",
          "[gl]") {
  TempDir dir("bad-state");
  const auto protocol = protocolIn(dir, kStaircase);
  const auto controller = makeController("depth-discrimination");
  controller->configure(protocol);
  const SessionResult first = stoppedSession(protocol, *controller, dir.path / "out", 4);
  // Rename track "b" in the last row's state: the file has the header and rows 2..5.
  std::vector<std::string> all = lines(slurp(first.resultsFile));
  REQUIRE(all.size() == 5);
  const std::size_t at = all[4].find("|b=");
  REQUIRE(at != std::string::npos);
  all[4].replace(at, 3, "|z=");
  std::string text;
  for (const std::string& l : all) {
    text += l + "\n";
  }
  spit(first.resultsFile, text);

  ModelObserver again(protocol, protocols::DisplayKind::Monitor2d, "S02");
  const SessionOptions resume = resumeOf(first);
  CHECK_THROWS_WITH(runSession(protocol, *controller, again, resume),
                    first.resultsFile.string() + ":5: column 'adaptive_state': unknown track 'z'");
  CHECK(slurp(first.resultsFile) == text);
}

TEST_CASE("a resume without a sidecar takes the session's start from its first row", "[gl]") {
  TempDir dir("no-sidecar");
  const auto protocol = protocolIn(dir, kStaircase);
  const auto controller = makeController("depth-discrimination");
  controller->configure(protocol);
  const SessionResult first = stoppedSession(protocol, *controller, dir.path / "out", 3);
  const results::Table rows = results::readCsvFile(first.resultsFile);
  const std::string firstStart(rows.cell(0, rows.columnIndex("started_utc")));
  REQUIRE(!firstStart.empty());
  fs::remove(first.sidecarFile);

  ModelObserver again(protocol, protocols::DisplayKind::Monitor2d, "S02");
  const SessionOptions resume = resumeOf(first);
  const SessionResult second = runSession(protocol, *controller, again, resume);
  CHECK(second.rowsResumed == 3);
  const std::string sidecar = slurp(second.sidecarFile);
  CHECK(sidecar.find("\"started_utc\": \"" + firstStart + "\"") != std::string::npos);
}

TEST_CASE("a headless session leaves frames_dropped missing rather than 0", "[gl]") {
  TempDir dir("dropped");
  const auto protocol = protocolIn(
      dir, "  <conditions><factor name=\"depthMm\"><level value=\"50\"/></factor></conditions>\n"
           "  <design repetitions=\"2\" order=\"sequential\"/>");
  const auto controller = makeController("depth-discrimination");
  controller->configure(protocol);
  ModelObserver observer(protocol, protocols::DisplayKind::Monitor2d, "S01");
  SessionOptions options;
  options.subjectId = "S01";
  options.outDir = dir.path / "out";
  const SessionResult result = runSession(protocol, *controller, observer, options);
  const results::Table table = results::readCsvFile(result.resultsFile);
  REQUIRE(table.rowCount() == 2);
  for (std::size_t r = 0; r < table.rowCount(); ++r) {
    CHECK(table.cell(r, table.columnIndex("frames_dropped")).empty());
    // 33 ms at 60 Hz: two frames, so the row does count what it can measure.
    CHECK(table.cell(r, table.columnIndex("frames_shown")) == "2");
  }
}

namespace {

// Records what the session shows and asks, in order: "I", "P" (after practice), "B", "E" for
// screens, "t<index>" for each question; answers through `inner`.
class RecordingObserver final : public Observer {
public:
  explicit RecordingObserver(Observer& inner, std::optional<std::size_t> stopAt = std::nullopt)
      : inner_(inner), stopAt_(stopAt) {}
  std::string description() const override { return inner_.description(); }
  void showScreen(ScreenKind kind, std::string_view text) override {
    static constexpr const char* kNames[] = {"I", "P", "B", "E"};
    events.push_back(std::string(kNames[static_cast<int>(kind)]) + ":" + std::string(text));
  }
  std::optional<Answer> answer(const ObserverQuestion& q) override {
    events.push_back("t" + std::to_string(q.spec.trialIndex));
    if (stopAt_ && q.spec.trialIndex == *stopAt_) {
      return std::nullopt;
    }
    return inner_.answer(q);
  }
  std::vector<std::string> events;

private:
  Observer& inner_;
  std::optional<std::size_t> stopAt_;
};

const std::string kScreens =
    R"(  <conditions><factor name="depthMm"><level value="50"/><level value="20"/></factor></conditions>
  <design repetitions="2" order="sequential"/>
  <practice trials="2"/>
  <screens>
    <instructions text="read me"/>
    <after-practice text="now for real"/>
    <break everyTrials="2" text="rest"/>
    <end text="thanks"/>
  </screens>)";

} // namespace

TEST_CASE("a session shows instructions, practice, breaks and the end screen in order", "[gl]") {
  TempDir dir("screens");
  const auto protocol = protocolIn(dir, kScreens);
  const auto controller = makeController("depth-discrimination");
  controller->configure(protocol);
  ModelObserver model(protocol, protocols::DisplayKind::Monitor2d, "S01");
  SessionOptions options;
  options.subjectId = "S01";
  options.outDir = dir.path / "out";

  // Practice 0-1, main trials 2-5; the break comes before main trial 2·1 + 1, i.e. index 4.
  RecordingObserver whole(model);
  runSession(protocol, *controller, whole, options);
  CHECK(whole.events == std::vector<std::string>{"I:read me", "t0", "t1", "P:now for real", "t2",
                                                 "t3", "B:rest", "t4", "t5", "E:thanks"});

  SECTION("a resume shows the instructions again but neither practice nor its end screen") {
    ModelObserver m2(protocol, protocols::DisplayKind::Monitor2d, "S01");
    RecordingObserver stopped(m2, 3);
    options.outDir = dir.path / "parts";
    const SessionResult first = runSession(protocol, *controller, stopped, options);
    CHECK(stopped.events ==
          std::vector<std::string>{"I:read me", "t0", "t1", "P:now for real", "t2", "t3"});
    ModelObserver m3(protocol, protocols::DisplayKind::Monitor2d, "S01");
    RecordingObserver resumed(m3);
    SessionOptions resume = options;
    resume.resumeFile = first.resultsFile;
    runSession(protocol, *controller, resumed, resume);
    CHECK(resumed.events ==
          std::vector<std::string>{"I:read me", "t3", "B:rest", "t4", "t5", "E:thanks"});
  }
}

TEST_CASE("an interleaved staircase and QUEST track converge on the model observer", "[gl]") {
  TempDir dir("quest");
  constexpr int kTrials = 60; // per track
  const std::string n = std::to_string(kTrials);
  const auto protocol = protocolIn(dir, R"(  <adaptive interleave="alternate">
    <staircase id="s" parameter="depthMm" start="60" up="1" down="2" stepSizes="8 4 2" min="1" max="100" maxTrials=")" +
                                            n + R"(" thresholdReversals="6"/>
    <quest id="q" parameter="depthMm" startLevel="15" startSdLog10="0.5" gamma="0.5" min="1" max="100" maxTrials=")" +
                                            n + R"("/>
  </adaptive>)");
  const auto controller = makeController("depth-discrimination");
  controller->configure(protocol);
  ModelObserver observer(protocol, protocols::DisplayKind::Monitor2d, "S04");
  SessionOptions options;
  options.subjectId = "S04";
  options.outDir = dir.path / "out";
  const SessionResult result = runSession(protocol, *controller, observer, options);
  REQUIRE(result.rowsWritten == 2 * kTrials);

  // Both tracks ran, alternating, each at levels of its own.
  const results::Table t = results::readCsvFile(result.resultsFile);
  for (std::size_t r = 0; r < t.rowCount(); ++r) {
    CHECK(t.cell(r, t.columnIndex("adaptive")) == (r % 2 == 0 ? "s" : "q"));
  }
  // The thresholds after the last trial, from the state the session recorded.
  AdaptiveTracks tracks(protocol);
  tracks.restore(t.cell(t.rowCount() - 1, t.columnIndex("adaptive_state")));
  const double staircase = *tracks.threshold(0);
  const double quest = *tracks.threshold(1);

  // The observer: p(d) = 0.5 + 0.5·Φ((d − 25) / 10). A 1-up-2-down staircase tracks
  // p = 1/√2, QUEST its pThreshold 0.82 (lapse δ = 0.01 in QUEST's model, 0 in the observer's,
  // a bias far below the bound). Target d = μ + σ·z with Φ(z) = 2p − 1.
  const double mu = 25.0;
  const double sigma = 10.0;
  const auto target = [&](double p) {
    // Φ⁻¹ by bisection on erfc, independent of the code under test.
    const double q = 2.0 * p - 1.0;
    double lo = -5.0, hi = 5.0;
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (0.5 * std::erfc(-mid / std::sqrt(2.0)) < q ? lo : hi) = mid;
    }
    return mu + sigma * 0.5 * (lo + hi);
  };
  // The bound: 4 standard errors of the best unbiased estimate from kTrials trials all placed
  // at the target (Cramér–Rao: 1 / √(n·I), I = ψ'(d)² / (ψ(1 − ψ)) per trial). Any real
  // procedure places trials less well, so this is the tightest bound the trial count allows.
  const auto bound = [&](double p) {
    const double z = (target(p) - mu) / sigma;
    const double slope = 0.5 * std::exp(-0.5 * z * z) / std::sqrt(2.0 * M_PI) / sigma;
    const double info = slope * slope / (p * (1.0 - p));
    return 4.0 / std::sqrt(kTrials * info);
  };
  const double pStaircase = 1.0 / std::sqrt(2.0);
  INFO("staircase " << staircase << " vs " << target(pStaircase) << " ± " << bound(pStaircase));
  INFO("QUEST " << quest << " vs " << target(0.82) << " ± " << bound(0.82));
  CHECK(std::abs(staircase - target(pStaircase)) < bound(pStaircase));
  CHECK(std::abs(quest - target(0.82)) < bound(0.82));
  // The two procedures aim at different points of one function: QUEST's lies higher.
  CHECK(target(0.82) - target(pStaircase) > 5.0);
}

TEST_CASE("after the exposure the session presents a black frame, or holds the last one", "[gl]") {
  TempDir dir("after");
  const std::string design =
      "  <conditions><factor name=\"depthMm\"><level value=\"50\"/></factor></conditions>\n"
      "  <design repetitions=\"2\" order=\"sequential\"/>";
  const auto black = protocolIn(dir, design);
  std::string xml = slurp(dir.path / "p.xml");
  xml.replace(xml.find("after=\"black\""), 13, "after=\"hold\"");
  spit(dir.path / "hold.xml", xml);
  const auto hold = protocols::loadProtocol(dir.path / "hold.xml");

  for (const protocols::Protocol* protocol : {&black, &hold}) {
    const bool isBlack = protocol == &black;
    INFO(protocol->sourceName());
    const auto controller = makeController("depth-discrimination");
    controller->configure(*protocol);
    ModelObserver model(*protocol, protocols::DisplayKind::Monitor2d, "S01");
    // The question carries what the display shows while the observer answers.
    class AfterObserver final : public Observer {
    public:
      explicit AfterObserver(Observer& inner) : inner_(inner) {}
      std::string description() const override { return inner_.description(); }
      void showScreen(ScreenKind, std::string_view) override {}
      std::optional<Answer> answer(const ObserverQuestion& q) override {
        seen.push_back(q.after);
        return inner_.answer(q);
      }
      std::vector<protocols::AfterExposure> seen;

    private:
      Observer& inner_;
    } observer(model);
    int blackFrames = 0;
    int litPixels = 0;
    int imagePixels = 0;
    SessionOptions options;
    options.subjectId = "S01";
    options.outDir = dir.path / (isBlack ? "black" : "hold");
    options.onTrial = [&](const TrialProgress& progress) {
      if (progress.afterFrame != nullptr) {
        ++blackFrames;
        REQUIRE(progress.afterFrame->monitor);
        const renderer::Image8& image = *progress.afterFrame->monitor;
        imagePixels += image.width * image.height;
        for (int y = 0; y < image.height; ++y) {
          for (int x = 0; x < image.width; ++x) {
            for (int c = 0; c < std::min(image.channels, 3); ++c) {
              litPixels += image.at(x, y, c) != 0 ? 1 : 0;
            }
          }
        }
      }
    };
    const SessionResult result = runSession(*protocol, *controller, observer, options);
    REQUIRE(result.rowsWritten == 2);
    const auto want = isBlack ? protocols::AfterExposure::Black : protocols::AfterExposure::Hold;
    CHECK(observer.seen == std::vector<protocols::AfterExposure>{want, want});
    CHECK(blackFrames == (isBlack ? 2 : 0));
    CHECK(imagePixels == (isBlack ? 2 * 96 * 54 : 0));
    CHECK(litPixels == 0);
    // The black frame is not part of the exposure: 33 ms at 60 Hz is 2 frames either way.
    const results::Table t = results::readCsvFile(result.resultsFile);
    CHECK(t.cell(0, t.columnIndex("frames_shown")) == "2");
  }
}

TEST_CASE("an error that stops a session is the one reported, even when the sidecar then fails",
          "[gl]") {
  TempDir dir("first-error");
  const auto protocol = protocolIn(dir, kStaircase);
  const auto controller = makeController("depth-discrimination");
  controller->configure(protocol);
  // On trial 2 the sidecar's name becomes a folder (so rewriting it fails), then the observer
  // fails with an error of its own.
  class FailingObserver final : public Observer {
  public:
    explicit FailingObserver(fs::path sidecar) : sidecar_(std::move(sidecar)) {}
    std::string description() const override { return "failing"; }
    void showScreen(ScreenKind, std::string_view) override {}
    std::optional<Answer> answer(const ObserverQuestion& q) override {
      if (q.spec.trialIndex == 2) {
        fs::remove(sidecar_);
        fs::create_directories(sidecar_ / "in-the-way");
        throw InputError("the observer gave up");
      }
      return Answer{"left", 500.0};
    }

  private:
    fs::path sidecar_;
  } observer(dir.path / "out" / "p_S02.json");
  SessionOptions options;
  options.subjectId = "S02";
  options.outDir = dir.path / "out";
  CHECK_THROWS_WITH(runSession(protocol, *controller, observer, options), "the observer gave up");
  // The rows before the error are kept.
  CHECK(results::readSessionFile(dir.path / "out" / "p_S02.csv").rows.size() == 2);
}

TEST_CASE("a resume at another refresh rate than the sidecar's is refused", "[gl]") {
  TempDir dir("refresh");
  const auto protocol = protocolIn(dir, kStaircase);
  const auto controller = makeController("depth-discrimination");
  controller->configure(protocol);
  const SessionResult first = stoppedSession(protocol, *controller, dir.path / "out", 3);
  std::string sidecar = slurp(first.sidecarFile);
  const std::string from = "\"refresh_hz\": 60,";
  REQUIRE(sidecar.find(from) != std::string::npos);
  sidecar.replace(sidecar.find(from), from.size(), "\"refresh_hz\": 75,");
  spit(first.sidecarFile, sidecar);
  const std::size_t line = lineWith(sidecar, "\"refresh_hz\"");

  ModelObserver again(protocol, protocols::DisplayKind::Monitor2d, "S02");
  const SessionOptions resume = resumeOf(first);
  CHECK_THROWS_WITH(runSession(protocol, *controller, again, resume),
                    first.sidecarFile.string() + ":" + std::to_string(line) +
                        ": the session ran at 75 Hz; this display runs at 60 Hz");
}
