// `depthcue analyze FILE... --adaptive` on sessions `depthcue run` wrote: the report in its
// four formats, the plots, and its messages.
#include "file_bytes.hpp"
#include "protocol_xml.hpp"
#include "run_command.hpp"
#include "session_fixtures.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <string>
#include <vector>

using depthcue::test::checkOneLineError;
using depthcue::test::runDepthcue;
using depthcue::test::runDepthcueOk;
using depthcue::test::SmallMonitorDir;
namespace fs = std::filesystem;

namespace {

// A staircase and a QUEST track, alternating, 12 trials each, run for two subjects.
struct AdaptiveRuns : SmallMonitorDir {
  fs::path protocol;
  std::vector<std::string> files;
  std::string runOutput; // the first run's stdout

  explicit AdaptiveRuns(const std::string& name) : SmallMonitorDir("analyze-adaptive-" + name) {
    using namespace depthcue::test;
    protocol =
        ProtocolXml{}
            .name("adaptive")
            .display("small.xml")
            .adaptive(
                "alternate",
                {R"(<staircase id="s" parameter="depthMm" start="60" up="1" down="2" stepSizes="8 4 2" min="1" max="100" maxTrials="12" thresholdReversals="2"/>)",
                 R"(<quest id="q" parameter="depthMm" startLevel="15" startSdLog10="0.5" gamma="0.5" min="1" max="100" maxTrials="12"/>)"})
            .set("exposure", "durationMs", "33")
            .modelObservers({modelObserver("monitor-2d", "5", psychometric("25", "10", "0"),
                                           reactionTime("900", "0.3"))})
            .writeTo(path() / "adaptive.xml");
    for (const char* subject : {"S01", "S02"}) {
      const auto run = runDepthcueOk(
          {"run", protocol.string(), "--subject", subject, "--out", (path() / "out").string()});
      if (runOutput.empty()) {
        runOutput = run.out;
      }
      files.push_back((path() / "out" / (std::string("adaptive_") + subject + ".csv")).string());
    }
  }

  std::vector<std::string> analyze(std::vector<std::string> more) const {
    std::vector<std::string> args = {"analyze"};
    args.insert(args.end(), files.begin(), files.end());
    args.push_back("--adaptive");
    args.insert(args.end(), more.begin(), more.end());
    return args;
  }
};

} // namespace

TEST_CASE("run prints each adaptive track's threshold at the end of the session") {
  const AdaptiveRuns runs("run");
  CHECK_THAT(runs.runOutput,
             Catch::Matches(R"([\s\S]*\ntrack s \(staircase, depthMm\): [^\n]*; finished: 12 of )"
                            R"(12 trials\ntrack q \(QUEST, depthMm\): threshold [0-9.]+, 95 % )"
                            R"(credible interval \[[0-9.]+, [0-9.]+\]; log10 [^\n]*; finished: )"
                            R"(12 of 12 trials\ndone: 24 trial\(s\) in [\s\S]*)"));
}

TEST_CASE("analyze --adaptive reports every track and the thresholds per group in each format") {
  const AdaptiveRuns runs("formats");
  const auto text = runDepthcueOk(runs.analyze({"--by", "subject"}));
  CHECK_THAT(text.out, Catch::StartsWith("adaptive tracks: 4 tracks from 48 rows from 2 files, "
                                         "replayed from their levels and answers (each row's "
                                         "adaptive_state checked); groups by subject\n"));
  CHECK_THAT(text.out,
             Catch::Matches(R"([\s\S]*\nsubject +session +track +procedure +trials +)"
                            R"(finished +threshold +sd +cred95 low +cred95 high +reversals +k)"
                            R"( +converged\nS01 +adaptive_S01 +s +staircase +12/12 +yes )"
                            R"([\s\S]*\nS02 +adaptive_S02 +q +quest +12/12 +yes [\s\S]*)"));
  CHECK_THAT(text.out, Catch::Contains("Thresholds per group and track (log-scale tracks pooled in "
                                       "log10; 95% CI: Student t):\ngroup"));

  const auto json = runDepthcueOk(runs.analyze({"--format", "json"}));
  CHECK_THAT(json.out, Catch::StartsWith("{\n  \"analysis\": \"adaptive\",\n  \"by\": [],\n"));
  CHECK_THAT(json.out, Catch::Contains("\"session\": \"adaptive_S02\", \"subject\": \"S02\", "
                                       "\"id\": \"q\", \"parameter\": \"depthMm\", "
                                       "\"procedure\": \"quest\""));
  CHECK_THAT(json.out, Catch::Contains("{\"group\": {}, \"track\": \"q\", \"scale\": \"log10\", "
                                       "\"n\": 2, \"without_estimate\": 0, \"mean\": "));

  const auto csv = runDepthcueOk(runs.analyze({"--format", "csv", "--by", "subject,display"}));
  CHECK_THAT(csv.out,
             Catch::StartsWith("subject,display,session,subject,track,parameter,procedure,trials,"
                               "max_trials,finished,estimate,mean_log10,sd_log10,mode_log10,"
                               "ci95_low_log10,ci95_high_log10,scale,k,reversals,sd,"
                               "convergence_level\nS01,small monitor,adaptive_S01,S01,s,depthMm,"
                               "staircase,12,12,1,"));

  const auto markdown = runDepthcueOk(runs.analyze({"--format", "markdown"}));
  CHECK_THAT(markdown.out, Catch::Contains("\n| session | track | procedure | trials |"));

  // --where keeps whole sessions.
  const auto one = runDepthcueOk(runs.analyze({"--where", "subject=S02", "--format", "json"}));
  CHECK_THAT(one.out, Catch::Contains("\n  \"where\": [{\"column\": \"subject\", \"value\": "
                                      "\"S02\"}],\n  \"rows\": 24,\n"));
  CHECK(one.out.find("\"session\": \"adaptive_S01\"") == std::string::npos);
  CHECK_THAT(one.out, Catch::Contains("\"session\": \"adaptive_S02\""));
}

TEST_CASE("analyze --adaptive --plot writes each track's levels and QUEST's posterior") {
  const AdaptiveRuns runs("plot");
  const fs::path plots = runs.path() / "plots";
  const auto result = runDepthcueOk(runs.analyze({"--plot", plots.string()}));
  for (const char* stem :
       {"adaptive_S01_s_levels", "adaptive_S01_q_levels", "adaptive_S01_q_posterior",
        "adaptive_S02_s_levels", "adaptive_S02_q_levels", "adaptive_S02_q_posterior"}) {
    for (const char* ext : {".png", ".svg"}) {
      const fs::path file = plots / (std::string(stem) + ext);
      INFO(file);
      CHECK(fs::file_size(file) > 1000);
      CHECK_THAT(result.err, Catch::Contains("wrote " + file.string() + "\n"));
    }
  }
  CHECK_FALSE(fs::exists(plots / "adaptive_S01_s_posterior.png")); // staircases have none
  // The answers' dots in their colour, the estimate's band in the legend.
  const std::string svg = depthcue::test::readBytes(plots / "adaptive_S01_q_levels.svg");
  CHECK_THAT(svg, Catch::Contains("#2e7d32")); // correct
  CHECK_THAT(svg, Catch::Contains("95% credible interval"));
  CHECK_THAT(depthcue::test::readBytes(plots / "adaptive_S01_q_posterior.svg"),
             Catch::Contains("QUEST posterior after 12 trials"));
  CHECK_THAT(result.out, Catch::StartsWith("adaptive tracks: 4 tracks"));
}

TEST_CASE("analyze --adaptive's messages name the option, or the file and row") {
  const AdaptiveRuns runs("errors");
  checkOneLineError({"analyze", "--adaptive"},
                    "depthcue analyze: missing result FILE (one or more CSV files)");
  checkOneLineError(runs.analyze({"--by", "subject,,display"}),
                    "depthcue analyze: --by 'subject,,display': expected column names separated "
                    "by commas");
  checkOneLineError(runs.analyze({"--fit", "psychometric"}),
                    "depthcue analyze: unknown option '--fit' (see 'depthcue analyze --help')");
  // The rows' protocol is found through the sidecar; from another folder its relative path is
  // not there, and the message says so and what to do.
  const auto elsewhere = runDepthcue(runs.analyze({}), "/");
  CHECK(elsewhere.exitCode == 0); // the sidecar's path is absolute here
  const fs::path gone = runs.path() / "gone.xml";
  fs::rename(runs.protocol, gone);
  const auto missing = runDepthcue(runs.analyze({}));
  CHECK(missing.exitCode == 2);
  CHECK_THAT(missing.err, Catch::StartsWith(runs.files[0] + ":2: column 'protocol_sha256': no "
                                                            "protocol with SHA-256 "));
  CHECK_THAT(missing.err, Catch::EndsWith("(its sidecar names '" + runs.protocol.string() +
                                          "', which is not there); name it with --protocol "
                                          "FILE\n"));
  const auto named = runDepthcue(runs.analyze({"--protocol", gone.string()}));
  CHECK(named.exitCode == 0);
  checkOneLineError(runs.analyze({"--protocol", (runs.path() / "none.xml").string()}),
                    (runs.path() / "none.xml").string() +
                        ": cannot open: No such file or directory");
}
