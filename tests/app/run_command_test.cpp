#include "depthcue/core/random.hpp"
#include "depthcue/results/csv_reader.hpp"
#include "depthcue/results/session_lock.hpp"
#include "depthcue/results/session_writer.hpp"
#include "file_bytes.hpp"
#include "protocol_xml.hpp"
#include "run_command.hpp"
#include "session_fixtures.hpp"

#include <catch2/catch.hpp>
#include <csignal>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

using depthcue::test::runDepthcue;
using depthcue::test::runDepthcueOk;
using depthcue::test::SmallMonitorDir;
using depthcue::test::timelessRows;
namespace fs = std::filesystem;

namespace {

// Two interleaved staircases of 30 trials each, 15 frames per exposure (geometry: drawn once
// and shown 15 times): long enough to be killed in the middle, short enough for a test.
fs::path writeStaircaseProtocol(const fs::path& file, int maxTrials = 30) {
  using namespace depthcue::test;
  const std::string n = std::to_string(maxTrials);
  return ProtocolXml{}
      .name("kill test")
      .display("small.xml")
      .adaptive(
          "random",
          {R"(<staircase id="high" parameter="depthMm" start="60" up="1" down="2" stepSizes="8 4 2" min="1" max="100" maxTrials=")" +
               n + R"(" thresholdReversals="2"/>)",
           R"(<staircase id="low" parameter="depthMm" start="5" up="1" down="2" stepSizes="8 4 2" min="1" max="100" maxTrials=")" +
               n + R"(" thresholdReversals="2"/>)"})
      .set("exposure", "durationMs", "250")
      .set("seed", "value", "99")
      .modelObservers({modelObserver("monitor-2d", "5", psychometric("20", "8", "0.02"),
                                     reactionTime("900", "0.3"))})
      .writeTo(file);
}

// The arguments of `depthcue run PROTOCOL --subject SUBJECT --out DIR`.
std::vector<std::string> runArgs(const fs::path& protocol, const std::string& subject,
                                 const fs::path& out) {
  return {"run", protocol.string(), "--subject", subject, "--out", out.string()};
}

// A `depthcue` child whose stdout the test reads.
struct Child {
  pid_t pid = -1;
  int out = -1; // the read end of its stdout
};

// Starts `depthcue args...` with stdout on a pipe and reads it until `lines` lines starting
// with "trial " have arrived (or the child closes it). With `pipeCapacityBytes`, the pipe holds
// only that much: a child whose output is no longer read then blocks once it has written that
// much more, wherever it is in its session (it flushes each trial line).
Child startUntilTrialLines(const std::vector<std::string>& args, int lines,
                           int pipeCapacityBytes = 0) {
  int pipeFds[2];
  REQUIRE(::pipe(pipeFds) == 0);
  if (pipeCapacityBytes > 0) {
    REQUIRE(::fcntl(pipeFds[1], F_SETPIPE_SZ, pipeCapacityBytes) >= pipeCapacityBytes);
  }
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    ::dup2(pipeFds[1], STDOUT_FILENO);
    ::close(pipeFds[0]);
    ::close(pipeFds[1]);
    depthcue::test::execDepthcue(args);
  }
  ::close(pipeFds[1]);
  std::string buffer;
  int seen = 0;
  char chunk[4096];
  while (seen < lines) {
    const ssize_t n = ::read(pipeFds[0], chunk, sizeof(chunk));
    if (n <= 0) {
      break;
    }
    buffer.append(chunk, static_cast<std::size_t>(n));
    seen = 0;
    std::istringstream in(buffer);
    for (std::string line; std::getline(in, line);) {
      seen += line.rfind("trial ", 0) == 0 ? 1 : 0;
    }
  }
  return Child{pid, pipeFds[0]};
}

// Kills `child` with SIGKILL; whether it died of the signal (rather than finishing first).
bool killChild(const Child& child) {
  ::kill(child.pid, SIGKILL);
  ::close(child.out);
  int status = 0;
  ::waitpid(child.pid, &status, 0);
  return WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
}

// Starts `depthcue args...`, waits for `lines` trial lines as startUntilTrialLines does, then
// kills the child with SIGKILL. Returns whether the child died of the signal. With `delayMs`,
// waits that long after the last of those lines before the kill, so it lands while the next
// trial is being rendered.
bool killAfterTrialLines(const std::vector<std::string>& args, int lines, int delayMs = 0) {
  const Child child = startUntilTrialLines(args, lines);
  if (delayMs > 0) {
    ::usleep(static_cast<useconds_t>(delayMs) * 1000);
  }
  return killChild(child);
}

// The refusal of a session file that another process holds.
std::string inUseMessage(const fs::path& file, pid_t holder) {
  return file.string() + ": in use by another depthcue session (pid " + std::to_string(holder) +
         "); wait for it to end, or stop that process, before running this session again";
}

} // namespace

TEST_CASE("a session killed with SIGKILL stays readable and resumes to the uninterrupted rows",
          "[gl]") {
  const SmallMonitorDir dir("run-kill");
  const fs::path protocol = writeStaircaseProtocol(dir.path() / "kill.xml");

  const auto whole = runDepthcueOk(runArgs(protocol, "S04", dir.path() / "whole"));
  const fs::path reference = dir.path() / "whole" / "kill_S04.csv";
  CHECK(whole.out.rfind("results: " + reference.string() + "\n", 0) == 0);
  // "results: ...", the note that S04 is subject number 4, 60 trial lines, the two tracks'
  // thresholds, "done: ...".
  CHECK(depthcue::test::lineCount(whole.out) == 1 + 1 + 60 + 2 + 1);

  const fs::path killed = dir.path() / "killed" / "kill_S04.csv";
  REQUIRE(killAfterTrialLines(runArgs(protocol, "S04", dir.path() / "killed"), 5));
  // Every row reported before the kill is on disk, and the file parses as it is.
  const depthcue::results::Table partial = depthcue::results::readCsvFile(killed);
  CHECK(partial.rowCount() >= 5);
  CHECK(partial.rowCount() < 60);
  const auto partialRows = timelessRows(killed);
  const auto referenceRows = timelessRows(reference);
  for (std::size_t r = 0; r < partialRows.size(); ++r) {
    CHECK(partialRows[r] == referenceRows[r]);
  }

  // As a power cut could leave it: half a record after the last complete one.
  std::ofstream(killed, std::ios::app) << "kill_S04,S04,kill.xml,0123";
  const auto resumed =
      runDepthcueOk({"run", protocol.string(), "--subject", "S04", "--resume", killed.string()});
  CHECK(resumed.err == "note: dropped a torn last line (26 bytes) of " + killed.string() + "\n");
  CHECK(resumed.out.rfind("resuming " + killed.string() + " after " +
                              std::to_string(partial.rowCount()) + " complete trial(s)\n",
                          0) == 0);
  CHECK(timelessRows(killed) == referenceRows);
  CHECK_FALSE(fs::exists(dir.path() / "killed" / "kill_S04-2.csv"));
}

TEST_CASE("run --resume refuses a session file another process holds, naming its pid, and "
          "changes nothing",
          "[gl]") {
  const SmallMonitorDir dir("run-locked");
  const fs::path protocol = writeStaircaseProtocol(dir.path() / "kill.xml");
  const fs::path killed = dir.path() / "killed" / "kill_S04.csv";
  REQUIRE(killAfterTrialLines(runArgs(protocol, "S04", dir.path() / "killed"), 5));
  std::ofstream(killed, std::ios::app) << "kill_S04,S04,kill.xml,0123"; // a torn tail too
  const fs::path sidecar = dir.path() / "killed" / "kill_S04.json";
  const std::string csvBefore = depthcue::test::readBytes(killed);
  const std::string sidecarBefore = depthcue::test::readBytes(sidecar);
  {
    const auto held = depthcue::results::SessionLock::acquire(killed);
    const auto refused = depthcue::test::checkOneLineError(
        {"run", protocol.string(), "--subject", "S04", "--resume", killed.string()},
        inUseMessage(killed, ::getpid()));
    CHECK(refused.out.empty());
    CHECK(depthcue::test::readBytes(killed) == csvBefore);
    CHECK(depthcue::test::readBytes(sidecar) == sidecarBefore);
  }
  // Let go, the same command resumes.
  runDepthcueOk({"run", protocol.string(), "--subject", "S04", "--resume", killed.string()});
  CHECK(depthcue::results::readCsvFile(killed).rowCount() == 60);
}

TEST_CASE("two concurrent resumes of one session: the second refuses naming the first's pid, "
          "and once the first is killed the session resumes to the uninterrupted rows",
          "[gl]") {
  const SmallMonitorDir dir("run-concurrent");
  const fs::path protocol = writeStaircaseProtocol(dir.path() / "kill.xml");
  runDepthcueOk(runArgs(protocol, "S04", dir.path() / "whole"));
  const auto referenceRows = timelessRows(dir.path() / "whole" / "kill_S04.csv");

  const fs::path killed = dir.path() / "killed" / "kill_S04.csv";
  REQUIRE(killAfterTrialLines(runArgs(protocol, "S04", dir.path() / "killed"), 5));
  const std::vector<std::string> resume = {"run", protocol.string(), "--subject",
                                           "S04", "--resume",        killed.string()};
  // The first resume holds the session mid-way: a whole session takes a fraction of a second,
  // so it is kept from finishing by its output, a one-page pipe no longer read after two trial
  // lines (the 50-odd lines still to come are more than a page). The second is refused while
  // the first is blocked there, lock held.
  const Child first = startUntilTrialLines(resume, 2, 4096);
  const auto second = depthcue::test::checkOneLineError(resume, inUseMessage(killed, first.pid));
  CHECK(second.out.empty());
  // Killed, the first holds nothing: the lock is the kernel's and died with it.
  REQUIRE(killChild(first));
  CHECK(fs::exists(depthcue::results::SessionLock::lockFileFor(killed))); // left, unlocked
  runDepthcueOk(resume);
  CHECK(timelessRows(killed) == referenceRows); // no row lost, none twice
  CHECK_FALSE(fs::exists(depthcue::results::SessionLock::lockFileFor(killed)));
}

TEST_CASE("run names the result file and never overwrites an earlier session", "[gl]") {
  const SmallMonitorDir dir("run-names");
  const fs::path protocol = writeStaircaseProtocol(dir.path() / "p.xml", 2);
  const std::string out = (dir.path() / "out").string();
  const auto first = runDepthcueOk(runArgs(protocol, "7", out));
  const auto second = runDepthcueOk(runArgs(protocol, "7", out));
  CHECK(first.out.rfind("results: " + out + "/p_7.csv\n", 0) == 0);
  CHECK(second.out.rfind("results: " + out + "/p_7-2.csv\n", 0) == 0);
  CHECK(fs::exists(out + "/p_7.json"));
  CHECK(fs::exists(out + "/p_7-2.json"));
}

TEST_CASE("run reports every usage and input error in one line") {
  const SmallMonitorDir dir("run-errors");
  const fs::path protocol = writeStaircaseProtocol(dir.path() / "p.xml");
  const std::string p = protocol.string();
  const auto check = [](const std::vector<std::string>& args, const std::string& message) {
    CHECK(depthcue::test::checkOneLineError(args, message).out.empty());
  };
  check({"run"}, "depthcue run: missing PROTOCOL.xml");
  check({"run", p}, "depthcue run: --subject ID is required");
  check({"run", p, "--subject", "S1", "--out", "x", "--resume", "y.csv"},
        "depthcue run: --out and --resume exclude each other (a resumed session stays in its "
        "file)");
  check({"run", p, "--subject", "S1", "--observer", "gui"},
        "depthcue run: --observer 'gui': unknown observer (known: model, image, human)");
  check({"run", p, "--subject", "S1", "--focus-settings", "a,b"},
        "depthcue run: --focus-settings: experiment 'depth-discrimination' asks for answers; "
        "focus settings belong to focus-squares");
  check({"run", p, "--subject", "S1", "--focus-settings", "a,,b"},
        "depthcue run: --focus-settings 'a,,b': an empty setting");
  check({"run", p, "--subject", "S1", "--speed", "2"},
        "depthcue run: unknown option '--speed' (see 'depthcue run --help')");
  check({"run", (dir.path() / "none.xml").string(), "--subject", "S1"},
        (dir.path() / "none.xml").string() + ": cannot open: No such file or directory");
  check({"run", p, "--subject", "S1", "--display",
         std::string(DEPTHCUE_SOURCE_DIR) + "/protocols/displays/stereo-monitor.xml"},
        p + ": has no <model-observer display=\"stereo-monitor\"> (needed by --observer model)");
  check({"run", p, "--subject", "S1", "--resume", (dir.path() / "none.csv").string()},
        (dir.path() / "none.csv").string() + ": cannot open: No such file or directory");
  // A file of another protocol's columns.
  std::ofstream(dir.path() / "other.csv") << "trial,response\n0,left\n";
  check({"run", p, "--subject", "S1", "--resume", (dir.path() / "other.csv").string()},
        (dir.path() / "other.csv").string() +
            ": header differs from this protocol's result columns: column 1 is 'trial', expected "
            "'session'");
}

TEST_CASE("focus squares saves each trial's images and records the settings entered", "[gl]") {
  const SmallMonitorDir dir("run-focus");
  const fs::path protocol = depthcue::test::ProtocolXml{}
                                .name("focus test")
                                .experiment("focus-squares", {})
                                .display("small.xml")
                                .levels("focusSetting", {"near", "far"})
                                .design("1", "sequential")
                                .set("exposure", "durationMs", "17")
                                .set("exposure", "after", "hold")
                                .drop("responses")
                                .set("seed", "value", "1")
                                .modelObservers({})
                                .writeTo(dir.path() / "focus.xml");
  const std::string out = (dir.path() / "out").string();
  const auto fromFactor = runDepthcueOk(runArgs(protocol, "1", out));
  CHECK(fs::exists(dir.path() / "out" / "focus_1_images" / "trial_000_near" / "monitor.png"));
  CHECK(fs::exists(dir.path() / "out" / "focus_1_images" / "trial_001_far" / "monitor.png"));
  const auto entered = runDepthcueOk({"run", protocol.string(), "--subject", "1", "--out", out,
                                      "--focus-settings", "0.6 m,1.2 m"});
  const depthcue::results::Table a = depthcue::results::readCsvFile(out + "/focus_1.csv");
  const depthcue::results::Table b = depthcue::results::readCsvFile(out + "/focus_1-2.csv");
  REQUIRE(a.rowCount() == 2);
  REQUIRE(b.rowCount() == 2);
  CHECK(a.cell(0, a.columnIndex("response")) == "near");
  CHECK(b.cell(0, b.columnIndex("response")) == "0.6 m");
  CHECK(b.cell(1, b.columnIndex("response")) == "1.2 m");
  // Nothing is scored: the cells are empty, not 0.
  CHECK(b.cell(0, b.columnIndex("correct")).empty());
  CHECK(b.cell(0, b.columnIndex("expected")).empty());
  CHECK(b.cell(0, b.columnIndex("reaction_time_ms")).empty());
  CHECK(b.cell(0, b.columnIndex("stimulus_level")).empty());
  const auto tooFew = runDepthcue(
      {"run", protocol.string(), "--subject", "1", "--out", out, "--focus-settings", "0.6 m"});
  CHECK(tooFew.exitCode == 2);
  CHECK(tooFew.err ==
        "depthcue run: --focus-settings lists 1 setting(s); the session has 2 trials\n");
  CHECK_FALSE(fs::exists(out + "/focus_1-3.csv"));

  // A session stopped after trial 0 and resumed with the same list: trial 1 still gets the
  // second entry (the list is indexed by trial, not by the answers asked since the start).
  const fs::path cut = out + "/focus_1-2.csv";
  const std::string text = depthcue::test::readBytes(cut);
  const std::size_t secondRow = text.find('\n', text.find('\n') + 1) + 1;
  depthcue::test::writeBytes(cut, text.substr(0, secondRow));
  REQUIRE(depthcue::results::readCsvFile(cut).rowCount() == 1);
  const auto resumed = runDepthcueOk({"run", protocol.string(), "--subject", "1", "--resume",
                                      cut.string(), "--focus-settings", "0.6 m,1.2 m"});
  const depthcue::results::Table c = depthcue::results::readCsvFile(cut);
  REQUIRE(c.rowCount() == 2);
  CHECK(c.cell(0, c.columnIndex("response")) == "0.6 m");
  CHECK(c.cell(1, c.columnIndex("response")) == "1.2 m");
}

TEST_CASE("run without GL fails before it creates a session file") {
  const SmallMonitorDir dir("run-no-gl");
  const fs::path protocol = writeStaircaseProtocol(dir.path() / "p.xml", 2);
  const fs::path out = dir.path() / "out";
  // No machine has a hundredth EGL device: context creation fails on every host.
  ::setenv("DEPTHCUE_EGL_PLATFORM", "device", 1);
  ::setenv("DEPTHCUE_EGL_DEVICE", "99", 1);
  const auto r = runDepthcue({"run", protocol.string(), "--subject", "S1", "--out", out.string()});
  ::unsetenv("DEPTHCUE_EGL_PLATFORM");
  ::unsetenv("DEPTHCUE_EGL_DEVICE");
  INFO(r.err);
  CHECK(r.exitCode == 2);
  // The device count after it depends on the machine.
  CHECK(r.err.rfind("EGL: device index 99 requested, ", 0) == 0);
  CHECK(r.out.empty());
  CHECK(depthcue::test::lineCount(r.err) == 1);
  // Nothing was written: no CSV, no sidecar (the folder may not even exist).
  std::size_t files = 0;
  if (fs::exists(out)) {
    for ([[maybe_unused]] const auto& entry : fs::directory_iterator(out)) {
      ++files;
    }
  }
  CHECK(files == 0);
}

TEST_CASE("run says which subject number an id maps to when the id is not that number", "[gl]") {
  const SmallMonitorDir dir("run-subject-number");
  const fs::path protocol = writeStaircaseProtocol(dir.path() / "p.xml", 1);
  const std::string out = (dir.path() / "out").string();
  const auto named = runDepthcueOk(runArgs(protocol, "S007", out));
  CHECK(named.out.find("\nnote: subject 'S007' is number 7 (trial order and stimuli follow the "
                       "number: any id with number 7 gets the same ones)\n") != std::string::npos);
  const auto plain = runDepthcueOk(runArgs(protocol, "7", out));
  CHECK(plain.out.find("note: subject") == std::string::npos);
  // The same number, the same stimuli: the digests of the two sessions agree row by row.
  const auto a = depthcue::results::readCsvFile(out + "/p_S007.csv");
  const auto b = depthcue::results::readCsvFile(out + "/p_7.csv");
  REQUIRE(a.rowCount() == b.rowCount());
  for (std::size_t r = 0; r < a.rowCount(); ++r) {
    CHECK(a.cell(r, a.columnIndex("trial_seed")) == b.cell(r, b.columnIndex("trial_seed")));
  }
}

TEST_CASE("a session killed in the middle of an exposure loses at most that trial", "[gl]") {
  const SmallMonitorDir dir("run-kill-mid");
  const fs::path protocol = writeStaircaseProtocol(dir.path() / "kill.xml");
  const auto whole = runDepthcueOk(runArgs(protocol, "S04", dir.path() / "whole"));
  const auto referenceRows = timelessRows(dir.path() / "whole" / "kill_S04.csv");
  REQUIRE(referenceRows.size() == 60);

  // 40 ms after the 5th "trial" line the child is normally inside the 15-frame exposure of
  // the next trial; on a loaded machine it may be anywhere later, or (rarely) already
  // finished. Only what holds in every case is asserted.
  const fs::path killed = dir.path() / "killed" / "kill_S04.csv";
  killAfterTrialLines(runArgs(protocol, "S04", dir.path() / "killed"), 5, 40);
  // The file parses; every reported row is in it, and every row in it is the uninterrupted
  // run's row (a row is on disk before its line is printed, so there may be more than 5).
  const auto partialRows = timelessRows(killed);
  CHECK(partialRows.size() >= 5);
  REQUIRE(partialRows.size() <= referenceRows.size());
  for (std::size_t r = 0; r < partialRows.size(); ++r) {
    CHECK(partialRows[r] == referenceRows[r]);
  }
  const auto resumed =
      runDepthcueOk({"run", protocol.string(), "--subject", "S04", "--resume", killed.string()});
  CHECK((resumed.err.empty() || resumed.err.rfind("note: dropped a torn last line (", 0) == 0));
  CHECK(timelessRows(killed) == referenceRows);
}

// Twenty kills at moments drawn from a seeded stream (the same on every machine): after 0 to 3
// new trial lines and 0 to 4 ms more (a headless trial takes about 1 ms here), so they land
// during start-up, the lock and resume checks, an exposure, or the write of a row. The first run is
// killed after its first trial line (its file then exists); each later kill lands in a --resume.
// After every kill the rows on disk are the uninterrupted run's first rows; the last resume
// completes the session to exactly those rows: none lost, none twice.
TEST_CASE("a session killed at 20 seeded random moments and resumed after each ends with the "
          "uninterrupted rows",
          "[gl]") {
  const SmallMonitorDir dir("run-kill-random");
  // 500 trials: a trial without a volume is drawn once and shown for its exposure, so trials
  // are short, and the session must outlast the twenty moments.
  const fs::path protocol = writeStaircaseProtocol(dir.path() / "kill.xml", 250);
  runDepthcueOk(runArgs(protocol, "S04", dir.path() / "whole"));
  const auto referenceRows = timelessRows(dir.path() / "whole" / "kill_S04.csv");
  REQUIRE(referenceRows.size() == 500);

  const fs::path killed = dir.path() / "killed" / "kill_S04.csv";
  const std::vector<std::string> resume = {"run", protocol.string(), "--subject",
                                           "S04", "--resume",        killed.string()};
  depthcue::Random moments(20261218);
  int kills = 0;
  bool finished = false;
  for (int k = 0; k < 20 && !finished; ++k) {
    const int lines = k == 0 ? 1 : static_cast<int>(moments.below(4));
    const auto delayUs = static_cast<useconds_t>(moments.below(4001));
    const Child child = startUntilTrialLines(
        k == 0 ? runArgs(protocol, "S04", dir.path() / "killed") : resume, lines);
    ::usleep(delayUs);
    finished = !killChild(child); // it ended on its own: the session was complete
    kills += finished ? 0 : 1;
    INFO("kill " << k + 1 << " after " << lines << " trial lines and " << delayUs << " us");
    const auto rows = timelessRows(killed);
    REQUIRE(rows.size() <= referenceRows.size());
    for (std::size_t r = 0; r < rows.size(); ++r) {
      CHECK(rows[r] == referenceRows[r]);
    }
  }
  if (timelessRows(killed).size() < referenceRows.size()) {
    runDepthcueOk(resume);
  }
  CHECK(timelessRows(killed) == referenceRows);
  // The moments are drawn so that the session outlasts them: were it to finish early, the
  // test would no longer kill 20 times.
  CHECK(kills == 20);
  CHECK_FALSE(fs::exists(dir.path() / "killed" / "kill_S04-2.csv"));
}

TEST_CASE("run --observer image answers from the stereo monitor's images into the CSV", "[gl]") {
  const SmallMonitorDir dir("run-image-observer");
  const fs::path protocol =
      depthcue::test::ProtocolXml{}
          .display(std::string(DEPTHCUE_SOURCE_DIR) + "/protocols/displays/monitor-2d.xml")
          .levels("depthMm", {"60"})
          .design("2", "sequential")
          .set("exposure", "durationMs", "50")
          .modelObservers({})
          .writeTo(dir.path() / "p.xml");
  const fs::path out = dir.path() / "out";
  auto args = runArgs(protocol, "S1", out);
  for (const char* extra : {"--observer", "image", "--display"}) {
    args.emplace_back(extra);
  }
  args.push_back(std::string(DEPTHCUE_SOURCE_DIR) + "/protocols/displays/stereo-monitor.xml");
  runDepthcueOk(args);
  const auto contents = depthcue::results::readSessionFile(out / "p_S1.csv");
  REQUIRE(contents.rows.size() == 2);
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(
        std::find(contents.header.begin(), contents.header.end(), name) - contents.header.begin());
  };
  for (const auto& row : contents.rows) {
    // 60 mm behind the screen is far above a stereoacuity-limited observer's threshold.
    CHECK(row[column("response")] == row[column("expected")]);
    CHECK(row[column("reaction_time_ms")].empty()); // it measures no time
  }
  std::ifstream sidecar(out / "p_S1.json");
  const std::string json((std::istreambuf_iterator<char>(sidecar)), {});
  CHECK_THAT(json, Catch::Contains("image observer (stereo-monitor, seed 42, subject S1; "
                                   "disparity noise 30 arcsec"));
}

TEST_CASE("run --observer image refuses what it cannot answer, in one line") {
  const std::string focus =
      std::string(DEPTHCUE_SOURCE_DIR) + "/protocols/experiments/focus_squares.xml";
  CHECK(depthcue::test::checkOneLineError(
            {"run", focus, "--subject", "S1", "--observer", "image"},
            "--observer image answers rotating-cylinder and depth-discrimination, not "
            "'focus-squares'")
            .out.empty());
  const SmallMonitorDir dir("run-image-errors");
  const std::string depth = writeStaircaseProtocol(dir.path() / "p.xml").string();
  CHECK(depthcue::test::checkOneLineError(
            {"run", depth, "--subject", "S1", "--observer", "image", "--focus-settings", "a"},
            "depthcue run: --focus-settings: the image observer answers from pixels; focus "
            "settings belong to focus-squares")
            .out.empty());
}
