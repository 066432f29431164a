// `analyze --adaptive`'s replay (adaptive_report.hpp) on real session files, and every way
// it refuses rows that the replay contradicts.
#include "depthcue/experiments/adaptive_report.hpp"
#include "depthcue/results/csv_field.hpp"
#include "depthcue/results/csv_reader.hpp"
#include "depthcue/results/pooling.hpp"
#include "depthcue/results/provenance.hpp"
#include "depthcue/results/session_writer.hpp"
#include "file_bytes.hpp"
#include "message_of.hpp"
#include "model_session.hpp"
#include "protocol_xml.hpp"
#include "session_fixtures.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <functional>
#include <string>

using namespace depthcue;
using namespace depthcue::experiments;
using test::messageOf;
namespace fs = std::filesystem;

namespace {

// A staircase and a QUEST track, alternating, 10 trials each, on a small monitor.
struct AdaptiveSession : test::SmallMonitorDir {
  fs::path protocolFile;
  fs::path resultsFile;

  explicit AdaptiveSession(const std::string& name, const std::string& subject = "S01")
      : SmallMonitorDir("adaptive-report-" + name, 96, 54) {
    test::ProtocolXml xml;
    xml.display("small.xml").set("exposure", "durationMs", "33");
    xml.modelObservers({test::modelObserver("monitor-2d", "5", test::psychometric("25", "10", "0"),
                                            test::reactionTime("900", "0.3"))});
    xml.adaptive(
        "alternate",
        {R"(<staircase id="s" parameter="depthMm" start="60" up="1" down="2" stepSizes="8 4 2" min="1" max="100" maxTrials="10" thresholdReversals="2"/>)",
         R"(<quest id="q" parameter="depthMm" startLevel="15" startSdLog10="0.5" gamma="0.5" min="1" max="100" maxTrials="10"/>)"});
    protocolFile = xml.writeTo(path() / "p.xml");
    resultsFile = run(subject);
  }

  fs::path run(const std::string& subject) const {
    const protocols::Protocol protocol = protocols::loadProtocol(protocolFile);
    return test::runModelSession(protocol, test::newSession(subject, path() / "out")).resultsFile;
  }

  // A copy of the results file as `name` with `edit` applied to its rows (header not included).
  fs::path edited(const std::string& name,
                  const std::function<void(std::vector<std::vector<std::string>>&,
                                           const std::vector<std::string>&)>& edit) const {
    results::SessionFileContents contents = results::readSessionFile(resultsFile);
    edit(contents.rows, contents.header);
    std::string bytes = results::csvRecord(contents.header);
    for (const auto& row : contents.rows) {
      bytes += results::csvRecord(row);
    }
    const fs::path file = path() / name;
    test::writeBytes(file, bytes);
    return file;
  }

  AdaptiveReport report(const fs::path& file, const AdaptiveRequest& request = {},
                        const std::vector<results::RowFilter>& filters = {}) const {
    AdaptiveRequest r = request;
    if (r.protocols.empty()) {
      r.protocols.push_back(protocolFile);
    }
    return adaptiveReport(results::readCsvFile(file), r, filters);
  }
};

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  REQUIRE(it != header.end());
  return static_cast<std::size_t>(it - header.begin());
}

} // namespace

TEST_CASE("a replay pools sessions into per-group thresholds in log10 for QUEST", "[gl]") {
  AdaptiveSession a("pool");
  const fs::path second = a.run("S02");
  const fs::path third = a.run("S03");
  const results::Table t = results::poolCsvFiles(
      std::vector<std::string>{a.resultsFile.string(), second.string(), third.string()});
  const AdaptiveReport r = adaptiveReport(t, {{"subject"}, {a.protocolFile}}, {});
  REQUIRE(r.tracks.size() == 6);
  CHECK(r.tracks[0].groupValues == std::vector<std::string>{"S01"});
  // Without --by the thresholds of one track id pool over every session.
  const AdaptiveReport all = adaptiveReport(t, {{}, {a.protocolFile}}, {});
  REQUIRE(all.groups.size() == 2);
  const GroupThresholds& q = all.groups[1];
  CHECK(q.track == "q");
  CHECK(q.logScale);
  CHECK(q.sessions == 3);
  // The geometric mean, its SD in log10 and a Student-t interval; on 2 df the t quantile has
  // the closed form (2p − 1) / √(2p(1 − p)).
  const double t975 = 0.95 / std::sqrt(2.0 * 0.975 * 0.025);
  double logs[3];
  for (int i = 0; i < 3; ++i) {
    logs[i] = std::log10(*all.tracks[static_cast<std::size_t>(2 * i + 1)].summary.estimate());
  }
  const double mean = (logs[0] + logs[1] + logs[2]) / 3.0;
  double ss = 0.0;
  for (const double l : logs) {
    ss += (l - mean) * (l - mean);
  }
  const double sd = std::sqrt(ss / 2.0);
  CHECK(*q.mean == Approx(std::pow(10.0, mean)).epsilon(1e-13));
  CHECK(*q.sd == Approx(sd).epsilon(1e-12));
  CHECK(*q.ciLow == Approx(std::pow(10.0, mean - t975 * sd / std::sqrt(3.0))).epsilon(1e-12));
  CHECK(*q.ciHigh == Approx(std::pow(10.0, mean + t975 * sd / std::sqrt(3.0))).epsilon(1e-12));
  const GroupThresholds& s = all.groups[0];
  CHECK(s.track == "s");
  CHECK_FALSE(s.logScale);
  CHECK(s.sessions + s.withoutEstimate == 3);
}

TEST_CASE("a replay finds the protocol through the sidecar when no --protocol is given", "[gl]") {
  AdaptiveSession a("sidecar");
  const AdaptiveReport r =
      adaptiveReport(results::readCsvFile(a.resultsFile), AdaptiveRequest{}, {});
  CHECK(r.tracks.size() == 2);
  // A copy without its sidecar has nothing to find the protocol by.
  const fs::path copy = a.edited("copy.csv", [](auto&, const auto&) {});
  const std::string sha = results::readCsvFile(copy).cell(0, 3).data();
  CHECK(messageOf([&] {
          adaptiveReport(results::readCsvFile(copy), AdaptiveRequest{}, {});
        }).find(copy.string() + ":2: column 'protocol_sha256': no protocol with SHA-256 ") == 0);
  // A sidecar naming a protocol that is no longer there says so.
  results::Provenance p;
  p.protocolPath = (a.path() / "gone.xml").string();
  test::writeBytes(results::sidecarPath(copy), results::provenanceJson(p));
  CHECK_THAT(messageOf([&] { adaptiveReport(results::readCsvFile(copy), AdaptiveRequest{}, {}); }),
             Catch::EndsWith("(its sidecar names '" + p.protocolPath +
                             "', which is not there); name it with --protocol FILE"));
}

TEST_CASE("a replay refuses rows its tracks contradict, naming the row and column", "[gl]") {
  AdaptiveSession a("refusals");
  const auto at = [](const fs::path& file, int line, const std::string& rest) {
    return file.string() + ":" + std::to_string(line) + ": " + rest;
  };
  SECTION("a level the track did not hand out") {
    const fs::path f = a.edited("level.csv", [](auto& rows, const auto& header) {
      rows[2][column(header, "stimulus_level")] = "61.5";
    });
    const std::string level(results::readCsvFile(a.resultsFile).cell(2, 12));
    CHECK(messageOf([&] { a.report(f); }) ==
          at(f, 4,
             "column 'stimulus_level': 61.5 is not the level track 's' hands out here (" + level +
                 ") when its earlier rows are replayed"));
  }
  SECTION("an answer that is not 0 or 1") {
    const fs::path f = a.edited("answer.csv", [](auto& rows, const auto& header) {
      rows[1][column(header, "correct")] = "yes";
    });
    CHECK(messageOf([&] { a.report(f); }) ==
          at(f, 3, "column 'correct': 'yes' is not an answer of an adaptive trial (0 or 1)"));
  }
  SECTION("an answer flipped after the session: the stored state disagrees") {
    const fs::path f = a.edited("flipped.csv", [](auto& rows, const auto& header) {
      std::string& c = rows[3][column(header, "correct")];
      c = c == "1" ? "0" : "1";
    });
    CHECK(messageOf([&] { a.report(f); }) ==
          at(f, 5,
             "column 'adaptive_state': differs from the state replaying the rows' levels "
             "and answers gives (the file was edited, or written by another procedure)"));
  }
  SECTION("a track the protocol does not have") {
    const fs::path f = a.edited("track.csv", [](auto& rows, const auto& header) {
      rows[0][column(header, "adaptive")] = "z";
    });
    CHECK(
        messageOf([&] { a.report(f); }) ==
        at(f, 2,
           "column 'adaptive': 'z' is not a track of protocol '" + a.protocolFile.string() + "'"));
  }
  SECTION("a row for a track that had finished") {
    const fs::path f = a.edited("extra.csv", [](auto& rows, const auto&) {
      rows.push_back(rows[rows.size() - 2]); // the staircase's last row again
    });
    CHECK(messageOf([&] { a.report(f); }) ==
          at(f, 22,
             "column 'adaptive': track 's' had already finished: a replay takes no more "
             "trials"));
  }
  SECTION("a --by column that changes within a track") {
    CHECK_THAT(messageOf([&] {
                 a.report(a.resultsFile, {{"expected"}, {}});
               }),
               Catch::Matches(a.resultsFile.string() +
                              R"(:[0-9]+: column 'expected': --by expected: '(left|right)' )"
                              R"(changes within track 's' \(its first row has '(left|right)'\); )"
                              R"(a track's rows form one group)"));
  }
  SECTION("a --where that keeps part of a track") {
    results::RowFilter filter{"expected", "left"};
    CHECK_THAT(messageOf([&] { a.report(a.resultsFile, {}, {filter}); }),
               Catch::Matches(a.resultsFile.string() +
                              R"(:[0-9]+: --where expected=left keeps some rows of track 's' )"
                              R"(of session 'p_S01' but not this one; a track is kept or left )"
                              R"(out whole)"));
  }
  SECTION("a trial number that is not one") {
    const fs::path f = a.edited("trial.csv", [](auto& rows, const auto& header) {
      rows[2][column(header, "trial")] = "-1";
    });
    CHECK(messageOf([&] { a.report(f); }) ==
          at(f, 4, "column 'trial': '-1' is not a trial number (a whole number >= 0)"));
  }
  SECTION("rows without adaptive trials") {
    const fs::path f = a.edited("fixed.csv", [](auto& rows, const auto& header) {
      for (auto& row : rows) {
        row[column(header, "adaptive")] = "";
      }
    });
    CHECK(messageOf([&] { a.report(f); }) ==
          "no adaptive trials in the selected rows (column 'adaptive' is empty throughout)");
  }
}

TEST_CASE("a session --where leaves out is not replayed, so its faults do not stop the report",
          "[gl]") {
  AdaptiveSession a("where-skip");
  // Another subject's copy with a broken state row, in the same pool.
  const fs::path broken = a.edited("broken.csv", [](auto& rows, const auto& header) {
    for (auto& row : rows) {
      row[column(header, "subject")] = "S99";
      row[column(header, "session")] = "p_S99";
    }
    rows[1][column(header, "adaptive_state")] = "s=staircase/1;|q=quest/1;";
  });
  const results::Table t =
      results::poolCsvFiles(std::vector<std::string>{a.resultsFile.string(), broken.string()});
  const AdaptiveReport kept =
      adaptiveReport(t, {{}, {a.protocolFile}}, {results::RowFilter{"subject", "S01"}});
  CHECK(kept.tracks.size() == 2);
  CHECK_THROWS_AS(adaptiveReport(t, {{}, {a.protocolFile}}, {}), InputError);
}
