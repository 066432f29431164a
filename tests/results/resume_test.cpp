#include "depthcue/core/error.hpp"
#include "depthcue/results/provenance.hpp"
#include "depthcue/results/result_schema.hpp"
#include "depthcue/results/resume.hpp"
#include "depthcue/results/session_writer.hpp"
#include "message_of.hpp"
#include "temp_files.hpp"

#include <catch2/catch.hpp>
#include <fstream>
#include <string>
#include <vector>

using namespace depthcue;
using namespace depthcue::results;
namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kFactors = {"rendering"};

ResumeExpectation expectation() {
  return ResumeExpectation{.header = resultHeader(kFactors),
                           .subject = "S02",
                           .protocolSha256 = "p-sha",
                           .displayName = "small monitor",
                           .displayFile = "small.xml",
                           .displaySha256 = "d-sha",
                           .refreshHz = 60.0,
                           .plannedSeeds = {"11", "12", "13"}};
}

TrialRecord rowOf(std::size_t trial, const std::string& seed) {
  TrialRecord r;
  r.subject = "S02";
  r.protocolSha256 = "p-sha";
  r.display = "small monitor";
  r.trial = trial;
  r.trialSeed = seed;
  r.conditions = {{"rendering", "mip"}};
  r.startedUtc = "2026-12-17T10:0" + std::to_string(trial) + ":00.000Z";
  return r;
}

// A session file of `rows`, written as a session writes it.
fs::path sessionFile(const test::TempDir& dir, const std::vector<TrialRecord>& rows) {
  const fs::path file = dir.path() / "s.csv";
  SessionWriter writer = SessionWriter::create(file, resultHeader(kFactors));
  for (const TrialRecord& r : rows) {
    writer.append(r);
  }
  return file;
}

std::string refusal(const fs::path& file, const ResumeExpectation& expected) {
  const std::string before = test::readBytes(file);
  const std::string message = test::messageOf<InputError>([&] { checkResume(file, expected); });
  CHECK(test::readBytes(file) == before); // a refused resume changes nothing
  return message;
}

} // namespace

TEST_CASE("a resumable file gives its rows, last trial, adaptive state and start") {
  const test::TempDir dir;
  TrialRecord second = rowOf(1, "12");
  second.adaptiveState = "d=staircase/1;";
  const fs::path file = sessionFile(dir, {rowOf(0, "11"), second, rowOf(2, "13")});
  std::ofstream(file, std::ios::app) << ",S02,torn"; // a torn last record
  const ResumedSession resumed = checkResume(file, expectation());
  CHECK(resumed.records.size() == 3);
  CHECK(resumed.lastTrial == std::optional<std::size_t>(2));
  CHECK(resumed.adaptiveState == "d=staircase/1;");
  CHECK(resumed.adaptiveStateLine == 3);
  CHECK(resumed.contents.tornBytes == 9);
  // Without a sidecar the session began with its first trial.
  CHECK(resumed.startedUtc == "2026-12-17T10:00:00.000Z");
  CHECK(resumed.resumedUtc.empty());
}

TEST_CASE("a resume is refused at the first row that is not this session's") {
  const test::TempDir dir;
  // Trial 1 (line 3) with one thing changed.
  const auto second = [](const auto& change) {
    TrialRecord r = rowOf(1, "12");
    change(r);
    return std::vector<TrialRecord>{rowOf(0, "11"), r};
  };
  const std::vector<std::pair<std::vector<TrialRecord>, std::string>> cases = {
      {second([](TrialRecord& r) { r.subject = "S05"; }),
       ":3: the session is subject 'S05', not 'S02'"},
      {second([](TrialRecord& r) { r.protocolSha256 = "edited"; }),
       ":3: written by a protocol with SHA-256 edited; this protocol's is p-sha (resume with the "
       "protocol file the session started with)"},
      {second([](TrialRecord& r) { r.display = "big monitor"; }),
       ":3: the session ran on display 'big monitor', not 'small monitor'"},
      {second([](TrialRecord& r) { r.trial = 0; }),
       ":3: column 'trial': '0' is not the next trial of this session's plan"},
      {{rowOf(3, "14")}, ":2: column 'trial': '3' is not the next trial of this session's plan"},
      {second([](TrialRecord& r) { r.trialSeed = "99"; }),
       ":3: column 'trial_seed': '99' differs from the plan's seed 12 for trial 1"},
  };
  for (const auto& [rows, message] : cases) {
    const fs::path file = sessionFile(dir, rows);
    CHECK(refusal(file, expectation()) == file.string() + message);
    fs::remove(file);
    fs::remove(sidecarPath(file)); // created with the file, never overwritten
  }
}

TEST_CASE("a resume is refused when the header is not this protocol's") {
  const test::TempDir dir;
  const fs::path file = sessionFile(dir, {rowOf(0, "11")});
  ResumeExpectation e = expectation();
  e.header = resultHeader(std::vector<std::string>{"method"});
  CHECK(refusal(file, e) == file.string() +
                                ": header differs from this protocol's result columns: column 13 "
                                "is 'rendering', expected 'method'");
}

TEST_CASE("a resume is refused when the sidecar names another display file or rate") {
  const test::TempDir dir;
  const fs::path file = sessionFile(dir, {rowOf(0, "11")});
  Provenance sidecar;
  sidecar.displaySha256 = "d-sha";
  sidecar.refreshHz = 60.0;
  sidecar.startedUtc = "2026-12-17T09:00:00.000Z";
  sidecar.resumedUtc = {"2026-12-17T09:30:00.000Z"};
  writeProvenance(sidecarPath(file), sidecar);
  const ResumedSession resumed = checkResume(file, expectation());
  CHECK(resumed.startedUtc == "2026-12-17T09:00:00.000Z");
  CHECK(resumed.resumedUtc == std::vector<std::string>{"2026-12-17T09:30:00.000Z"});

  ResumeExpectation edited = expectation();
  edited.displaySha256 = "other";
  const std::string message = refusal(file, edited);
  CHECK(message.rfind(sidecarPath(file).string() + ":", 0) == 0);
  CHECK(message.find(": the session ran on a display file with SHA-256 d-sha; small.xml has "
                     "other (resume with the display file the session started with)") !=
        std::string::npos);
  ResumeExpectation faster = expectation();
  faster.refreshHz = 120.0;
  CHECK(refusal(file, faster).find(": the session ran at 60 Hz; this display runs at 120 Hz") !=
        std::string::npos);
}
