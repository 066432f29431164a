#include "depthcue/core/error.hpp"
#include "depthcue/results/csv_reader.hpp"
#include "depthcue/results/provenance.hpp"
#include "depthcue/results/result_schema.hpp"
#include "depthcue/results/session_writer.hpp"
#include "message_of.hpp"
#include "temp_files.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

using namespace depthcue;
using namespace depthcue::results;
using depthcue::test::messageOf;
using depthcue::test::readBytes;
using depthcue::test::TempDir;
namespace fs = std::filesystem;

namespace {

void append(const fs::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary | std::ios::app);
  out << bytes;
}

const std::vector<std::string> kHeader = {"trial", "response", "rt"};

// Creates `file` with kHeader and `rows`; the rows the writer counted.
std::size_t writeRows(const fs::path& file, const std::vector<std::vector<std::string>>& rows) {
  SessionWriter writer = SessionWriter::create(file, kHeader);
  for (const auto& row : rows) {
    writer.appendRow(row);
  }
  return writer.rowsWritten();
}

} // namespace

TEST_CASE("a session file is never overwritten") {
  TempDir dir;
  const fs::path file = dir.path() / "s.csv";
  {
    SessionWriter writer = SessionWriter::create(file, kHeader);
    writer.appendRow(std::vector<std::string>{"0", "left", "512"});
  }
  const std::string before = readBytes(file);
  REQUIRE(before == "trial,response,rt\n0,left,512\n");
  CHECK(messageOf<IoError>([&] { SessionWriter::create(file, kHeader); }) ==
        file.string() +
            ": already exists; a session file is never overwritten (continue it "
            "with --resume " +
            file.string() + ")");
  CHECK(readBytes(file) == before);
}

TEST_CASE("createUnique takes the next free name instead of overwriting") {
  TempDir dir;
  const SessionWriter a = SessionWriter::createUnique(dir.path() / "sub", "demo_S01", kHeader);
  const SessionWriter b = SessionWriter::createUnique(dir.path() / "sub", "demo_S01", kHeader);
  const SessionWriter c = SessionWriter::createUnique(dir.path() / "sub", "demo_S01", kHeader);
  CHECK(a.path() == dir.path() / "sub" / "demo_S01.csv");
  CHECK(b.path() == dir.path() / "sub" / "demo_S01-2.csv");
  CHECK(c.path() == dir.path() / "sub" / "demo_S01-3.csv");
}

TEST_CASE("missing values are written as empty cells and read back as missing") {
  TempDir dir;
  const fs::path file = dir.path() / "s.csv";
  CHECK(writeRows(file, {{"0", "left", ""}, {"1", "say \"hi\", then", "2.5"}}) == 2);
  CHECK(readBytes(file) == "trial,response,rt\n0,left,\n1,\"say \"\"hi\"\", then\",2.5\n");
  const Table table = readCsvFile(file);
  REQUIRE(table.rowCount() == 2);
  CHECK_FALSE(table.number(0, 2).has_value());
  CHECK(table.cell(1, 1) == "say \"hi\", then");
  CHECK(*table.number(1, 2) == 2.5);
}

TEST_CASE("a row with the wrong number of fields is refused") {
  TempDir dir;
  SessionWriter writer = SessionWriter::create(dir.path() / "s.csv", kHeader);
  CHECK(messageOf<InputError>([&] {
          writer.appendRow(std::vector<std::string>{"0", "left"});
        }) == (dir.path() / "s.csv").string() + ": a row of 2 fields for 3 columns");
  CHECK(writer.rowsWritten() == 0);
}

TEST_CASE("a torn last line is detected, dropped on resume, and the next row follows it") {
  TempDir dir;
  const fs::path file = dir.path() / "s.csv";
  writeRows(file, {{"0", "left", "500"}, {"1", "right", "600"}});
  const std::string complete = readBytes(file);
  SECTION("torn in an unquoted field") {
    append(file, "2,lef");
    const SessionFileContents contents = readSessionFile(file);
    CHECK(contents.rows.size() == 2);
    CHECK(contents.tornBytes == 5);
    CHECK(contents.completeBytes == complete.size());
  }
  SECTION("torn inside a quoted field that holds a line break") {
    append(file, "2,\"two\nlines");
    const SessionFileContents contents = readSessionFile(file);
    CHECK(contents.rows.size() == 2);
    CHECK(contents.tornBytes == 12);
  }
  SECTION("torn just before the final line break") {
    append(file, "2,left,700");
    SessionFileContents contents;
    SessionWriter writer = SessionWriter::resume(file, kHeader, contents);
    CHECK(contents.rows.size() == 2);
    CHECK(contents.rows[1] == std::vector<std::string>{"1", "right", "600"});
    CHECK(writer.rowsWritten() == 2);
    writer.appendRow(std::vector<std::string>{"2", "left", "710"});
    CHECK(readBytes(file) == complete + "2,left,710\n");
    CHECK(readCsvFile(file).rowCount() == 3);
  }
}

TEST_CASE("a complete file resumes without losing a byte") {
  TempDir dir;
  const fs::path file = dir.path() / "s.csv";
  { SessionWriter::create(file, kHeader).appendRow(std::vector<std::string>{"0", "left", ""}); }
  SessionFileContents contents;
  SessionWriter writer = SessionWriter::resume(file, kHeader, contents);
  CHECK(contents.tornBytes == 0);
  writer.appendRow(std::vector<std::string>{"1", "right", "3"});
  CHECK(readBytes(file) == "trial,response,rt\n0,left,\n1,right,3\n");
}

TEST_CASE("resuming a file with other columns names the first difference") {
  TempDir dir;
  const fs::path file = dir.path() / "s.csv";
  { SessionWriter::create(file, std::vector<std::string>{"trial", "answer", "rt"}); }
  SessionFileContents contents;
  CHECK(messageOf<InputError>([&] { SessionWriter::resume(file, kHeader, contents); }) ==
        file.string() + ": header differs from this protocol's result columns: "
                        "column 2 is 'answer', expected 'response'");
}

TEST_CASE("a file without a complete header line is not a session file") {
  TempDir dir;
  const fs::path file = dir.path() / "s.csv";
  append(file, "trial,resp");
  CHECK(messageOf<InputError>([&] { readSessionFile(file); }) ==
        file.string() + ":1: no complete header line; not a session file");
  CHECK(messageOf<IoError>([&] { readSessionFile(dir.path() / "missing.csv"); }) ==
        (dir.path() / "missing.csv").string() + ": cannot open: No such file or directory");
}

TEST_CASE("the result header puts the factor columns between the digest and the level") {
  const std::vector<std::string> factors = {"depthMm", "rendering"};
  const std::vector<std::string> header = resultHeader(factors);
  const std::size_t digest = columnPosition(header, "stimulus_digest");
  CHECK(header[digest + 1] == "depthMm");
  CHECK(header[digest + 2] == "rendering");
  CHECK(header[digest + 3] == "stimulus_level");
  CHECK(header.front() == "session");
  CHECK(header.size() == leadingResultColumns().size() + 2 + trailingResultColumns().size());
  for (const char* column :
       {"session", "subject", "protocol", "protocol_sha256", "display", "experiment", "block",
        "trial", "practice", "trial_seed", "stimulus_digest", "stimulus_level", "response",
        "correct", "error_size", "reaction_time_ms", "frames_shown", "frames_dropped"}) {
    INFO(column);
    CHECK(std::count(header.begin(), header.end(), column) == 1);
  }
}

TEST_CASE("a factor may not shadow a result column") {
  const std::vector<std::string> clash = {"trial"};
  CHECK_THROWS_WITH(resultHeader(clash),
                    "factor 'trial' has the name of a result column; rename the factor");
  const std::vector<std::string> twice = {"a", "a"};
  CHECK_THROWS_WITH(resultHeader(twice), "factor 'a' appears twice");
}

TEST_CASE("the provenance sidecar is written atomically and keeps its start on resume") {
  TempDir dir;
  Provenance p;
  p.session = "demo_S01";
  p.subject = "S\"01\"\n";
  p.startedUtc = "2024-01-02T03:04:05.678Z";
  p.resumedUtc = {"2024-01-02T04:00:00.000Z", "2024-01-02T05:00:00.000Z"};
  p.refreshHz = 12.5;
  p.sessionSeed = 18446744073709551615ULL;
  p.status = "running";
  const fs::path file = sidecarPath(dir.path() / "demo_S01.csv");
  CHECK(file == dir.path() / "demo_S01.json");
  writeProvenance(file, p);
  CHECK_FALSE(fs::exists(file.string() + ".tmp"));
  const std::string text = readBytes(file);
  CHECK(text.find("  \"subject\": \"S\\\"01\\\"\\n\",\n") != std::string::npos);
  CHECK(text.find("  \"session_seed\": \"18446744073709551615\",\n") != std::string::npos);
  CHECK(text.find("  \"refresh_hz\": 12.5,\n") != std::string::npos);
  CHECK(text.find("  \"ended_utc\": null,\n") != std::string::npos);
  const auto kept = readKeptProvenance(file);
  REQUIRE(kept.has_value());
  CHECK(kept->startedUtc == p.startedUtc);
  CHECK(kept->resumedUtc == p.resumedUtc);
  CHECK_FALSE(readKeptProvenance(dir.path() / "none.json").has_value());
}

TEST_CASE("utcNow is ISO 8601 with milliseconds") {
  const std::string now = utcNow();
  REQUIRE(now.size() == 24);
  CHECK(now[4] == '-');
  CHECK(now[10] == 'T');
  CHECK(now[19] == '.');
  CHECK(now.back() == 'Z');
}

TEST_CASE("createUnique creates every missing folder of a nested path, and only those") {
  TempDir dir;
  // Three new levels below an existing folder: each is created (and its parent synced, which
  // only fails loudly: a folder that cannot be opened to sync would throw IoError here).
  const fs::path nested = dir.path() / "a" / "b" / "c";
  SessionWriter writer = SessionWriter::createUnique(nested, "s", kHeader);
  CHECK(writer.path() == nested / "s.csv");
  CHECK(fs::is_directory(dir.path() / "a" / "b"));
  CHECK(readBytes(nested / "s.csv") == "trial,response,rt\n");
  // An existing folder: nothing new, the next free name.
  SessionWriter second = SessionWriter::createUnique(nested, "s", kHeader);
  CHECK(second.path() == nested / "s-2.csv");
}

TEST_CASE("createUnique never replaces an existing sidecar: it takes the next stem free for "
          "both files") {
  TempDir dir;
  // A sidecar without its CSV (the CSV moved away, or lost): the stem is still taken.
  std::ofstream(dir.path() / "demo_S01.json") << "{\"kept\": true}\n";
  std::ofstream(dir.path() / "demo_S01-2.csv") << "trial,response,rt\n";
  const SessionWriter writer = SessionWriter::createUnique(dir.path(), "demo_S01", kHeader);
  CHECK(writer.path() == dir.path() / "demo_S01-3.csv");
  CHECK(fs::exists(dir.path() / "demo_S01-3.json")); // created with the CSV, exclusively
  CHECK(readBytes(dir.path() / "demo_S01.json") == "{\"kept\": true}\n");
  CHECK_FALSE(fs::exists(dir.path() / "demo_S01.csv"));    // no CSV left at the taken stem
  CHECK_FALSE(fs::exists(dir.path() / "demo_S01-2.json")); // nor a sidecar beside a taken CSV
}

TEST_CASE("create refuses a path whose sidecar exists and leaves no file behind") {
  TempDir dir;
  const fs::path file = dir.path() / "s.csv";
  std::ofstream(dir.path() / "s.json") << "{}\n";
  CHECK(messageOf<IoError>([&] { SessionWriter::create(file, kHeader); }) ==
        (dir.path() / "s.json").string() +
            ": already exists; a session's sidecar is never overwritten (choose another session "
            "name)");
  CHECK_FALSE(fs::exists(file));
  CHECK(readBytes(dir.path() / "s.json") == "{}\n");
}

TEST_CASE("an empty sidecar, created with its session file and never written, keeps nothing") {
  TempDir dir;
  { SessionWriter::create(dir.path() / "s.csv", kHeader); }
  CHECK(readBytes(dir.path() / "s.json").empty());
  CHECK_FALSE(readKeptProvenance(dir.path() / "s.json").has_value());
}
