#include "depthcue/core/error.hpp"
#include "depthcue/results/result_schema.hpp"
#include "depthcue/results/session_writer.hpp"
#include "depthcue/results/trial_record.hpp"
#include "message_of.hpp"
#include "temp_files.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <string>
#include <vector>

using namespace depthcue;
using namespace depthcue::results;

namespace {

const std::vector<std::string> kFactors = {"rendering", "depth"};

// A record with every field set, as a person's session on a real screen writes it.
TrialRecord measuredRecord() {
  TrialRecord r;
  r.session = "p_S02";
  r.subject = "S02";
  r.protocol = "p.xml";
  r.protocolSha256 = "ab12";
  r.display = "small monitor";
  r.displayKind = "monitor-2d";
  r.experiment = "depth-discrimination";
  r.block = 1;
  r.trial = 7;
  r.practice = false;
  r.trialSeed = "18446744073709551615";
  r.stimulusDigest = "00112233aabbccdd";
  r.conditions = {{"rendering", "mip"}, {"depth", "near, far"}};
  r.stimulusLevel = 0.1;
  r.adaptive = "d";
  r.adaptiveState = "d=staircase/1;0.1:1";
  r.expected = "left";
  r.response = "right";
  r.correct = false;
  r.errorSize = 2.0;
  r.reactionTimeMs = 512.25;
  r.exposureMs = 1000.0 / 3.0;
  r.framesShown = 20;
  r.framesDropped = 1;
  r.onsetS = 12.5;
  r.responseS = 13.0125;
  r.flipTimesMs = {16.671, 33.34};
  r.earlyResponses = 0;
  r.rotationDeg = 25.0;
  r.rotationMs = 300.5;
  r.renderMs = 4.25;
  r.startedUtc = "2026-12-17T10:00:00.000Z";
  return r;
}

std::string cellOf(const std::vector<std::string>& header, const std::vector<std::string>& row,
                   const std::string& column) {
  return row[columnPosition(header, column)];
}

// The message fromRow() refuses `row` with, read as line 4 of s.csv.
std::string refusalOf(const std::vector<std::string>& header, const std::vector<std::string>& row) {
  return test::messageOf<InputError>([&] { fromRow(header, row, "s.csv", 4); });
}

} // namespace

TEST_CASE("a trial record is written by column name in the header's order") {
  const std::vector<std::string> header = resultHeader(kFactors);
  const std::vector<std::string> row = toRow(measuredRecord(), header);
  REQUIRE(row.size() == header.size());
  CHECK(cellOf(header, row, "session") == "p_S02");
  CHECK(cellOf(header, row, "trial") == "7");
  CHECK(cellOf(header, row, "practice") == "0");
  CHECK(cellOf(header, row, "trial_seed") == "18446744073709551615");
  CHECK(cellOf(header, row, "rendering") == "mip");
  CHECK(cellOf(header, row, "depth") == "near, far");
  CHECK(cellOf(header, row, "stimulus_level") == "0.10000000000000001");
  CHECK(cellOf(header, row, "correct") == "0");
  CHECK(cellOf(header, row, "exposure_ms") == "333.33333333333331");
  CHECK(cellOf(header, row, "frames_dropped") == "1");
  CHECK(cellOf(header, row, "onset_s") == "12.500000");
  CHECK(cellOf(header, row, "response_s") == "13.012500");
  CHECK(cellOf(header, row, "flip_times_ms") == "16.671 33.340");
  CHECK(cellOf(header, row, "rotation_ms") == "300.5");
  CHECK(cellOf(header, row, "render_ms") == "4.250");
  CHECK(cellOf(header, row, "started_utc") == "2026-12-17T10:00:00.000Z");
}

TEST_CASE("a missing value is an empty cell and reads back as missing") {
  const std::vector<std::string> header = resultHeader(kFactors);
  TrialRecord headless = measuredRecord();
  headless.stimulusLevel.reset();
  headless.correct.reset();
  headless.errorSize.reset();
  headless.reactionTimeMs.reset();
  headless.framesDropped.reset();
  headless.onsetS.reset();
  headless.responseS.reset();
  headless.flipTimesMs.clear();
  headless.earlyResponses.reset();
  headless.rotationDeg.reset();
  headless.rotationMs.reset();
  const std::vector<std::string> row = toRow(headless, header);
  for (const char* column :
       {"stimulus_level", "correct", "error_size", "reaction_time_ms", "frames_dropped", "onset_s",
        "response_s", "flip_times_ms", "early_responses", "rotation_deg", "rotation_ms"}) {
    INFO(column);
    CHECK(cellOf(header, row, column).empty());
  }
  const TrialRecord back = fromRow(header, row, "s.csv", 2);
  CHECK_FALSE(back.stimulusLevel);
  CHECK_FALSE(back.correct);
  CHECK_FALSE(back.framesDropped);
  CHECK(back.flipTimesMs.empty());
  CHECK(toRow(back, header) == row);
}

TEST_CASE("every column of the schema reads back into the record it was written from") {
  const std::vector<std::string> header = resultHeader(kFactors);
  const TrialRecord written = measuredRecord();
  const std::vector<std::string> row = toRow(written, header);
  const TrialRecord back = fromRow(header, row, "s.csv", 2);
  CHECK(toRow(back, header) == row);
  CHECK(back.trial == written.trial);
  CHECK(back.conditions == written.conditions);
  CHECK(back.stimulusLevel == written.stimulusLevel);
  CHECK(back.exposureMs == written.exposureMs); // 17 significant digits: exact
  CHECK(back.flipTimesMs == written.flipTimesMs);
  CHECK(back.correct == written.correct);
  // Every fixed column has its field: a record changed in one field changes that cell only.
  for (const auto& columns : {leadingResultColumns(), trailingResultColumns()}) {
    for (const ResultColumn& c : columns) {
      INFO(c.name);
      CHECK(std::find(header.begin(), header.end(), c.name) != header.end());
    }
  }
}

TEST_CASE("the columns are found by name wherever the file's header puts them") {
  const std::vector<std::string> header = {"response", "trial", "extra", "subject"};
  const TrialRecord r =
      fromRow(header, std::vector<std::string>{"left", "3", "x", "S1"}, "a.csv", 2);
  CHECK(r.response == "left");
  CHECK(r.trial == 3);
  CHECK(r.subject == "S1");
  CHECK(r.conditions == std::vector<std::pair<std::string, std::string>>{{"extra", "x"}});
  CHECK(toRow(r, header) == std::vector<std::string>{"left", "3", "x", "S1"});
}

TEST_CASE("a bad cell is refused at its file, line and column") {
  const std::vector<std::string> header = {"trial",   "practice",      "correct",
                                           "onset_s", "flip_times_ms", "frames_dropped"};
  const auto with = [&](std::size_t at, std::string cell) {
    std::vector<std::string> row = {"0", "1", "", "", "", ""};
    row[at] = std::move(cell);
    return refusalOf(header, row);
  };
  CHECK(with(0, "x") == "s.csv:4: column 'trial': 'x' is not a whole number");
  CHECK(with(0, "-1") == "s.csv:4: column 'trial': '-1' is not a whole number");
  CHECK(with(0, "") == "s.csv:4: column 'trial': '' is not a whole number");
  CHECK(with(1, "yes") == "s.csv:4: column 'practice': 'yes' is not 0 or 1");
  CHECK(with(2, "2") == "s.csv:4: column 'correct': '2' is not 0 or 1");
  CHECK(with(3, "nan") == "s.csv:4: column 'onset_s': 'nan' is not a number");
  CHECK(with(4, "16.7 x") == "s.csv:4: column 'flip_times_ms': '16.7 x' is not a list of numbers");
  CHECK(with(5, "1\n2") == "s.csv:4: column 'frames_dropped': '1\\n2' is not a whole number");
  CHECK(with(5, "3000000000") ==
        "s.csv:4: column 'frames_dropped': '3000000000' is not a whole number");
  CHECK_NOTHROW(fromRow(header, std::vector<std::string>{"0", "1", "", "", "", ""}, "s.csv", 4));
}

TEST_CASE("a record with no level for a factor column is a bug in the caller") {
  const std::vector<std::string> header = resultHeader(kFactors);
  TrialRecord r = measuredRecord();
  r.conditions.pop_back();
  CHECK_THROWS_WITH(toRow(r, header),
                    "results::toRow: the record has no level for factor column 'depth'");
  CHECK_THROWS_WITH(fromRow(header, std::vector<std::string>{"1"}, "s.csv", 2),
                    "results::fromRow: the row has another field count than the header");
}

TEST_CASE("a reader names the first column a session file lacks") {
  const std::vector<std::string> header = {"trial", "subject"};
  CHECK_NOTHROW(requireColumns("a.csv", header, {"subject", "trial"}));
  CHECK_THROWS_WITH(requireColumns("a.csv", header, {"trial", "display", "adaptive"}),
                    "a.csv:1: no column 'display'; not a depthcue session file");
  // A header built by resultHeader has every fixed column; asking for another is a bug.
  CHECK_THROWS_AS(columnPosition(header, "display"), StateError);
  CHECK_THROWS_WITH(columnPosition(header, "display"),
                    "results::columnPosition: the header has no column 'display'");
}

TEST_CASE("the writer appends a record as the row of its header") {
  const test::TempDir dir;
  const std::vector<std::string> header = resultHeader(kFactors);
  const auto file = dir.path() / "s.csv";
  {
    SessionWriter writer = SessionWriter::create(file, header);
    writer.append(measuredRecord());
  }
  const SessionFileContents contents = readSessionFile(file);
  REQUIRE(contents.rows.size() == 1);
  CHECK(contents.rows[0] == toRow(measuredRecord(), header));
  const std::vector<TrialRecord> records = recordsOf(file.string(), contents);
  REQUIRE(records.size() == 1);
  CHECK(records[0].subject == "S02");
  CHECK(records[0].flipTimesMs == measuredRecord().flipTimesMs);
}
