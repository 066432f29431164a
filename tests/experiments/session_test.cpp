#include "depthcue/analysis/psychometric.hpp"
#include "depthcue/core/random.hpp"
#include "depthcue/experiments/adaptive_report.hpp"
#include "depthcue/experiments/adaptive_summary.hpp"
#include "depthcue/experiments/adaptive_tracks.hpp"
#include "depthcue/experiments/controller.hpp"
#include "depthcue/experiments/model_observer.hpp"
#include "depthcue/experiments/session.hpp"
#include "depthcue/experiments/trial_plan.hpp"
#include "depthcue/results/csv_reader.hpp"
#include "depthcue/results/session_writer.hpp"
#include "file_bytes.hpp"
#include "message_of.hpp"
#include "model_session.hpp"
#include "protocol_xml.hpp"
#include "session_fixtures.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <sstream>
#include <string>

using namespace depthcue;
using namespace depthcue::experiments;
using test::readBytes;
using test::resumedSession;
using test::runModelSession;
using test::writeBytes;
namespace fs = std::filesystem;

namespace {

// A scratch folder with a small 96 x 54 monitor for the session's protocol.
struct SessionDir : test::SmallMonitorDir {
  explicit SessionDir(const std::string& name) : SmallMonitorDir("session-" + name, 96, 54) {}
};

// The sessions' protocol: a 33 ms exposure on the small monitor and a model observer whose
// threshold (mu 25, sigma 10, no lapses) the tests know; the design is each test's own.
test::ProtocolXml sessionXml() {
  test::ProtocolXml xml;
  xml.display("small.xml").set("exposure", "durationMs", "33");
  return xml.modelObservers({test::modelObserver(
      "monitor-2d", "5", test::psychometric("25", "10", "0"), test::reactionTime("900", "0.3"))});
}

// Two interleaved 1-up-2-down staircases of 12 trials, from far above and far below.
test::ProtocolXml staircaseXml() {
  return sessionXml().adaptive(
      "alternate",
      {R"(<staircase id="a" parameter="depthMm" start="60" up="1" down="2" stepSizes="8 4 2" min="1" max="100" maxTrials="12" thresholdReversals="2"/>)",
       R"(<staircase id="b" parameter="depthMm" start="5" up="1" down="2" stepSizes="8 4 2" min="1" max="100" maxTrials="12" thresholdReversals="2"/>)"});
}

protocols::Protocol protocolIn(const SessionDir& dir, const test::ProtocolXml& xml,
                               const std::string& name = "p.xml") {
  return protocols::loadProtocol(xml.writeTo(dir.path() / name));
}

} // namespace

TEST_CASE("the analysis recovers the model observer's threshold from a session", "[gl]") {
  SessionDir dir("fit");
  std::vector<std::string> levels;
  for (int d = 5; d <= 60; d += 5) {
    levels.push_back(std::to_string(d));
  }
  const auto protocol =
      protocolIn(dir, sessionXml().levels("depthMm", levels).design("25", "shuffled"));
  const SessionResult result =
      runModelSession(protocol, test::newSession("S03", dir.path() / "out"));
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
  SessionDir dir("digest");
  const auto protocol =
      protocolIn(dir, sessionXml().levels("depthMm", {"50", "7.5"}).design("3", "shuffled"));
  const SessionResult result =
      runModelSession(protocol, test::newSession("S11", dir.path() / "out"));
  const results::Table table = results::readCsvFile(result.resultsFile);
  REQUIRE(table.rowCount() == 6);

  // Another controller and plan, built from nothing but the protocol and the subject.
  const auto fresh = makeController("depth-discrimination");
  fresh->configure(protocols::loadProtocol(dir.path() / "p.xml"));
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
  const std::string sidecar = readBytes(result.sidecarFile);
  CHECK(sidecar.find("\"status\": \"complete\"") != std::string::npos);
  CHECK(sidecar.find("\"trials_completed\": 6") != std::string::npos);
  CHECK(sidecar.find("\"session_seed\": \"" + std::to_string(sessionSeed) + "\"") !=
        std::string::npos);
}

TEST_CASE("an aborted staircase session resumes to the rows of an uninterrupted one", "[gl]") {
  SessionDir dir("resume");
  const auto protocol = protocolIn(dir, staircaseXml());

  const SessionResult reference =
      runModelSession(protocol, test::newSession("S02", dir.path() / "whole"));
  REQUIRE(reference.rowsWritten == 24);

  const SessionResult first =
      runModelSession(protocol, test::newSession("S02", dir.path() / "parts"), 9);
  CHECK(first.aborted);
  CHECK(first.rowsWritten == 9);
  CHECK(readBytes(first.sidecarFile).find("\"status\": \"aborted\"") != std::string::npos);

  const SessionResult second = runModelSession(protocol, resumedSession("S02", first.resultsFile));
  CHECK(second.resultsFile == first.resultsFile);
  CHECK(second.rowsResumed == 9);
  CHECK(second.rowsWritten == 15);
  CHECK(depthcue::test::timelessRows(second.resultsFile) ==
        depthcue::test::timelessRows(reference.resultsFile));
  const std::string sidecar = readBytes(second.sidecarFile);
  CHECK(sidecar.find("\"status\": \"complete\"") != std::string::npos);
  CHECK(sidecar.find("\"resumed_utc\": [\"") != std::string::npos);

  SECTION("a resume by another subject is refused") {
    CHECK_THROWS_WITH(runModelSession(protocol, resumedSession("S05", first.resultsFile)),
                      first.resultsFile.string() + ":2: the session is subject 'S02', not 'S05'");
  }
  SECTION("a resume with an edited protocol is refused") {
    const auto edited =
        protocolIn(dir, staircaseXml().put(test::verbatimElement("", "<!-- edited -->")), "p2.xml");
    const std::string message = test::messageOf<InputError>(
        [&] { runModelSession(edited, resumedSession("S02", first.resultsFile)); });
    CHECK(message.find(":2: written by a protocol with SHA-256 " + protocol.sha256() +
                       "; this protocol's is " + edited.sha256()) != std::string::npos);
  }
}

TEST_CASE("a staircase that has stopped gives no more trials, and its seeds stay reserved",
          "[gl]") {
  SessionDir dir("stop");
  const auto protocol = protocolIn(
      dir,
      sessionXml().adaptive(
          "alternate",
          {R"(<staircase id="a" parameter="depthMm" start="60" up="1" down="1" stepSizes="10" min="1" max="100" stopReversals="2" maxTrials="20" thresholdReversals="2"/>)"}));
  const SessionResult result =
      runModelSession(protocol, test::newSession("S01", dir.path() / "out"));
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

// A session of staircaseXml() for S02 stopped before trial `stopAt`, in a folder of its own.
struct StoppedStaircase {
  StoppedStaircase(const std::string& name, std::size_t stopAt)
      : dir(name), protocol(protocolIn(dir, staircaseXml())),
        first(runModelSession(protocol, test::newSession("S02", dir.path() / "out"), stopAt)) {}
  SessionDir dir;
  protocols::Protocol protocol;
  SessionResult first;
};

// With `bytes` in `resultsFile`, resuming it as `subject` fails with `message` and leaves the
// bytes as they were.
void checkResumeRefused(const protocols::Protocol& protocol, const fs::path& resultsFile,
                        const std::string& bytes, const std::string& subject,
                        const std::string& message) {
  writeBytes(resultsFile, bytes);
  CHECK_THROWS_WITH(runModelSession(protocol, resumedSession(subject, resultsFile)), message);
  CHECK(readBytes(resultsFile) == bytes);
}

// Replaces the first `from` in `file` (it must be there) by `to`; returns the new bytes.
std::string replaceInFile(const fs::path& file, const std::string& from, const std::string& to) {
  std::string bytes = readBytes(file);
  const std::size_t at = bytes.find(from);
  REQUIRE(at != std::string::npos);
  writeBytes(file, bytes.replace(at, from.size(), to));
  return bytes;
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

} // namespace

TEST_CASE("a refused resume leaves the file byte for byte as it was, torn tail included", "[gl]") {
  const auto& [dir, protocol, first] = StoppedStaircase("refused", 4);
  REQUIRE(first.rowsWritten == 4);
  // A torn record, as a kill in the middle of a write would leave it.
  checkResumeRefused(protocol, first.resultsFile,
                     readBytes(first.resultsFile) + "S02,S02,p.xml,abc", "S05",
                     first.resultsFile.string() + ":2: the session is subject 'S02', not 'S05'");
}

TEST_CASE("a resume on a display file edited under the same name is refused", "[gl]") {
  const auto& [dir, protocol, first] = StoppedStaircase("display-edit", 3);
  const std::string before = readBytes(first.resultsFile);

  // Same name, same refresh rate, other bytes (a viewing distance changed in place).
  replaceInFile(dir.path() / "small.xml", "distanceMm=\"600\"", "distanceMm=\"700\"");
  const auto edited = protocols::loadProtocol(dir.path() / "p.xml");
  REQUIRE(edited.display().name() == protocol.display().name());
  REQUIRE(edited.sha256() == protocol.sha256());

  const std::string sidecar = readBytes(first.sidecarFile);
  const std::size_t line = lineWith(sidecar, "\"display_sha256\"");
  REQUIRE(line > 0);
  checkResumeRefused(edited, first.resultsFile, before, "S02",
                     first.sidecarFile.string() + ":" + std::to_string(line) +
                         ": the session ran on a display file with SHA-256 " +
                         protocol.displaySha256() + "; " + edited.displayFile().string() + " has " +
                         edited.displaySha256() +
                         " (resume with the display file the session started with)");
}

TEST_CASE("a resumed file whose adaptive state does not parse is refused at its row and column",
          "[gl]") {
  const auto& [dir, protocol, first] = StoppedStaircase("bad-state", 4);
  // Rename track "b" in the last row's state: the file has the header and rows 2..5.
  std::vector<std::string> all = lines(readBytes(first.resultsFile));
  REQUIRE(all.size() == 5);
  const std::size_t at = all[4].find("|b=");
  REQUIRE(at != std::string::npos);
  all[4].replace(at, 3, "|z=");
  std::string text;
  for (const std::string& l : all) {
    text += l + "\n";
  }
  checkResumeRefused(protocol, first.resultsFile, text, "S02",
                     first.resultsFile.string() + ":5: column 'adaptive_state': unknown track 'z'");
}

TEST_CASE("a resume without a sidecar takes the session's start from its first row", "[gl]") {
  const auto& [dir, protocol, first] = StoppedStaircase("no-sidecar", 3);
  const results::Table rows = results::readCsvFile(first.resultsFile);
  const std::string firstStart(rows.cell(0, rows.columnIndex("started_utc")));
  REQUIRE(!firstStart.empty());
  fs::remove(first.sidecarFile);

  const SessionResult second = runModelSession(protocol, resumedSession("S02", first.resultsFile));
  CHECK(second.rowsResumed == 3);
  const std::string sidecar = readBytes(second.sidecarFile);
  CHECK(sidecar.find("\"started_utc\": \"" + firstStart + "\"") != std::string::npos);
}

TEST_CASE("a headless session leaves frames_dropped missing rather than 0", "[gl]") {
  SessionDir dir("dropped");
  const auto protocol =
      protocolIn(dir, sessionXml().levels("depthMm", {"50"}).design("2", "sequential"));
  const SessionResult result =
      runModelSession(protocol, test::newSession("S01", dir.path() / "out"));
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
    // Appends: GCC 12 warns (-Wrestrict, falsely) on "literal" + std::string here.
    events.push_back(std::string("t").append(std::to_string(q.spec.trialIndex)));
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

// Two practice trials, four main trials in two conditions, a break every two trials and every
// screen there is.
test::ProtocolXml screensXml() {
  using test::XmlElement;
  return sessionXml()
      .levels("depthMm", {"50", "20"})
      .design("2", "sequential")
      .put(XmlElement{"practice", {{"trials", "2"}}})
      .put(XmlElement{"screens",
                      {},
                      {XmlElement{"instructions", {{"text", "read me"}}},
                       XmlElement{"after-practice", {{"text", "now for real"}}},
                       XmlElement{"break", {{"everyTrials", "2"}, {"text", "rest"}}},
                       XmlElement{"end", {{"text", "thanks"}}}}});
}

} // namespace

TEST_CASE("a session shows instructions, practice, breaks and the end screen in order", "[gl]") {
  SessionDir dir("screens");
  const auto protocol = protocolIn(dir, screensXml());
  test::ModelSession session(protocol, "S01");

  // Practice 0-1, main trials 2-5; the break comes before main trial 2·1 + 1, i.e. index 4.
  RecordingObserver whole(session.model);
  session.run(test::newSession("S01", dir.path() / "out"), whole);
  CHECK(whole.events == std::vector<std::string>{"I:read me", "t0", "t1", "P:now for real", "t2",
                                                 "t3", "B:rest", "t4", "t5", "E:thanks"});

  SECTION("a resume shows the instructions again but neither practice nor its end screen") {
    test::ModelSession parts(protocol, "S01");
    RecordingObserver stopped(parts.model, 3);
    const SessionResult first = parts.run(test::newSession("S01", dir.path() / "parts"), stopped);
    CHECK(stopped.events ==
          std::vector<std::string>{"I:read me", "t0", "t1", "P:now for real", "t2", "t3"});
    test::ModelSession again(protocol, "S01");
    RecordingObserver resumed(again.model);
    again.run(resumedSession("S01", first.resultsFile), resumed);
    CHECK(resumed.events ==
          std::vector<std::string>{"I:read me", "t3", "B:rest", "t4", "t5", "E:thanks"});
  }
}

TEST_CASE("an interleaved staircase and QUEST track converge on the model observer", "[gl]") {
  SessionDir dir("quest");
  constexpr int kTrials = 60; // per track
  const std::string n = std::to_string(kTrials);
  const auto protocol = protocolIn(
      dir,
      sessionXml().adaptive(
          "alternate",
          {R"(<staircase id="s" parameter="depthMm" start="60" up="1" down="2" stepSizes="8 4 2" min="1" max="100" maxTrials=")" +
               n + R"(" thresholdReversals="6"/>)",
           R"(<quest id="q" parameter="depthMm" startLevel="15" startSdLog10="0.5" gamma="0.5" min="1" max="100" maxTrials=")" +
               n + R"("/>)"}));
  const SessionResult result =
      runModelSession(protocol, test::newSession("S04", dir.path() / "out"));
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

namespace {

// The model observer's point of proportion correct p: its p(d) = 0.5 + 0.5·Φ((d − 25) / 10),
// so d = 25 + 10·z with Φ(z) = 2p − 1 (Φ⁻¹ by bisection on erfc, independent of the code
// under test).
double observerPoint(double p) {
  const double q = 2.0 * p - 1.0;
  double lo = -5.0, hi = 5.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(-mid / std::sqrt(2.0)) < q ? lo : hi) = mid;
  }
  return 25.0 + 10.0 * 0.5 * (lo + hi);
}

// The "adaptive_tracks" line of a sidecar, as written.
std::string sidecarTracks(const fs::path& sidecar) {
  const std::string text = readBytes(sidecar);
  const std::string key = "\"adaptive_tracks\": ";
  const std::size_t at = text.find(key);
  REQUIRE(at != std::string::npos);
  return text.substr(at + key.size(), text.find('\n', at) - at - key.size());
}

std::string jsonList(const std::vector<TrackSummary>& tracks) {
  std::string out = "[";
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    out += (i > 0 ? ", " : "") + trackSummaryJson(tracks[i]);
  }
  return out + "]";
}

} // namespace

TEST_CASE("QUEST's 95 % credible interval covers the model observer's 82 % point in 20 sessions",
          "[gl]") {
  // 20 sessions of 40 QUEST trials, each subject's own seed. QUEST assumes a Weibull on log
  // level with β 3.5; the observer is a normal ogive on linear depth, so the model is not
  // QUEST's and nominal coverage is not guaranteed: the test states what it gets. A calibrated
  // 95 % interval covers in 19 of 20 on average; fewer than 16 happens with chance 0.26 %.
  SessionDir dir("quest-coverage");
  const auto protocol = protocolIn(
      dir,
      sessionXml().adaptive(
          "alternate",
          {R"(<quest id="q" parameter="depthMm" startLevel="15" startSdLog10="0.5" gamma="0.5" min="1" max="100" maxTrials="40"/>)"}));
  const double target = observerPoint(0.82);
  int covered = 0;
  double sumError = 0.0;
  for (int subject = 1; subject <= 20; ++subject) {
    const std::string id = fmt::format("S{:02}", subject);
    const SessionResult result = runModelSession(protocol, test::newSession(id, dir.path() / id));
    REQUIRE(result.tracks.size() == 1);
    const TrackSummary& s = result.tracks[0];
    REQUIRE(s.quest);
    CHECK(s.finished);
    const double low = std::pow(10.0, s.quest->lowLog10);
    const double high = std::pow(10.0, s.quest->highLog10);
    UNSCOPED_INFO(id << ": " << *s.estimate() << " [" << low << ", " << high << "]");
    covered += low <= target && target <= high ? 1 : 0;
    sumError += std::log10(*s.estimate()) - std::log10(target);
  }
  INFO("target " << target << "; covered in " << covered << " of 20; mean log10 error "
                 << sumError / 20.0);
  WARN("QUEST 95 % credible interval covered the observer's 82 % point ("
       << target << " mm) in " << covered << " of 20; mean log10 error " << sumError / 20.0);
  CHECK(covered >= 16);
}

TEST_CASE("a session's track estimates reach its result and sidecar, and a replay of its rows "
          "reproduces them",
          "[gl]") {
  SessionDir dir("track-summary");
  const auto protocol = protocolIn(
      dir,
      sessionXml().adaptive(
          "alternate",
          {R"(<staircase id="s" parameter="depthMm" start="60" up="1" down="2" stepSizes="8 4 2" min="1" max="100" maxTrials="20" thresholdReversals="4"/>)",
           R"(<quest id="q" parameter="depthMm" startLevel="15" startSdLog10="0.5" gamma="0.5" min="1" max="100" maxTrials="20"/>)"}));
  const SessionResult result =
      runModelSession(protocol, test::newSession("S05", dir.path() / "out"));
  REQUIRE(result.tracks.size() == 2);
  CHECK(result.tracks[0].id == "s");
  CHECK(result.tracks[1].id == "q");
  CHECK(result.tracks[0].finished);
  CHECK(result.tracks[1].stopRule == "finished: 20 of 20 trials");
  // The estimates are those of the tracks' last recorded state.
  const results::Table t = results::readCsvFile(result.resultsFile);
  AdaptiveTracks tracks(protocol);
  tracks.restore(t.cell(t.rowCount() - 1, t.columnIndex("adaptive_state")));
  CHECK(result.tracks[0].estimate() == tracks.threshold(0));
  CHECK(*result.tracks[1].estimate() == Approx(*tracks.threshold(1)).epsilon(1e-15));
  CHECK(sidecarTracks(result.sidecarFile) == jsonList(result.tracks));
  // The replay, from the rows' levels and answers alone, says the same to the last digit.
  const AdaptiveReport report = adaptiveReport(t, {{}, {protocol.sourceName()}}, {});
  REQUIRE(report.tracks.size() == 2);
  std::vector<TrackSummary> replayed;
  for (const ReplayedTrack& r : report.tracks) {
    CHECK(r.session == "p_S05");
    CHECK(r.levels.size() == 20);
    replayed.push_back(r.summary);
  }
  CHECK(jsonList(replayed) == jsonList(result.tracks));
  // The replay marks the staircase's reversals where its reversal levels are.
  std::vector<double> marked;
  const ReplayedTrack& staircase = report.tracks[0];
  for (std::size_t i = 0; i < staircase.levels.size(); ++i) {
    if (staircase.reversal[i]) {
      marked.push_back(staircase.levels[i]);
    }
  }
  CHECK(marked == staircase.summary.staircase->reversalLevels);
}

TEST_CASE("a session stopped early reports its tracks cut short", "[gl]") {
  SessionDir dir("track-cut");
  const auto protocol = protocolIn(dir, staircaseXml());
  const SessionResult result =
      runModelSession(protocol, test::newSession("S06", dir.path() / "out"), 7);
  REQUIRE(result.aborted);
  REQUIRE(result.tracks.size() == 2);
  CHECK_FALSE(result.tracks[0].finished);
  CHECK(result.tracks[0].stopRule == "cut short after 4 of 12 trials");
  CHECK(result.tracks[1].stopRule == "cut short after 3 of 12 trials");
  CHECK(sidecarTracks(result.sidecarFile) == jsonList(result.tracks));
}

TEST_CASE("after the exposure the session presents a black frame, or holds the last one", "[gl]") {
  SessionDir dir("after");
  test::ProtocolXml xml = sessionXml().levels("depthMm", {"50"}).design("2", "sequential");
  const auto black = protocolIn(dir, xml);
  const auto hold = protocolIn(dir, xml.set("exposure", "after", "hold"), "hold.xml");

  for (const protocols::Protocol* protocol : {&black, &hold}) {
    const bool isBlack = protocol == &black;
    INFO(protocol->sourceName());
    test::ModelSession session(*protocol, "S01");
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
    } observer(session.model);
    int blackFrames = 0;
    int litPixels = 0;
    int imagePixels = 0;
    SessionOptions options = test::newSession("S01", dir.path() / (isBlack ? "black" : "hold"));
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
    const SessionResult result = session.run(options, observer);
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
  SessionDir dir("first-error");
  const auto protocol = protocolIn(dir, staircaseXml());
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
  } observer(dir.path() / "out" / "p_S02.json");
  CHECK_THROWS_WITH(runSession(protocol, *configuredController(protocol), observer,
                               test::newSession("S02", dir.path() / "out")),
                    "the observer gave up");
  // The rows before the error are kept.
  CHECK(results::readSessionFile(dir.path() / "out" / "p_S02.csv").rows.size() == 2);
}

TEST_CASE("a resume at another refresh rate than the sidecar's is refused", "[gl]") {
  const auto& [dir, protocol, first] = StoppedStaircase("refresh", 3);
  const std::string sidecar =
      replaceInFile(first.sidecarFile, "\"refresh_hz\": 60,", "\"refresh_hz\": 75,");
  const std::size_t line = lineWith(sidecar, "\"refresh_hz\"");

  CHECK_THROWS_WITH(runModelSession(protocol, resumedSession("S02", first.resultsFile)),
                    first.sidecarFile.string() + ":" + std::to_string(line) +
                        ": the session ran at 75 Hz; this display runs at 60 Hz");
}
