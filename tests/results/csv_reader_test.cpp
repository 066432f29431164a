#include "child_process.hpp"
#include "message_of.hpp"
#include "temp_files.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/results/csv_field.hpp"
#include "depthcue/results/csv_reader.hpp"

#include <catch2/catch.hpp>
#include <sys/stat.h>

using depthcue::InputError;
using depthcue::IoError;
using depthcue::results::readCsvFile;
using depthcue::results::Table;
using namespace depthcue::test; // TempDir, messageOf

namespace {

Table readText(const TempDir& dir, const std::string& bytes) {
  return readCsvFile(dir.write("t.csv", bytes));
}

// The message readCsvFile throws for `bytes` (written to bad.csv in a folder of its own), with
// the folder removed from it.
std::string errorOf(const std::string& bytes) {
  static const TempDir dir;
  const std::string path = dir.write("bad.csv", bytes);
  return dir.withoutPath(messageOf<InputError>([&] { readCsvFile(path); }));
}

std::vector<std::string> row(const Table& t, std::size_t r) {
  std::vector<std::string> cells;
  for (std::size_t c = 0; c < t.columnCount(); ++c) {
    cells.emplace_back(t.cell(r, c));
  }
  return cells;
}

using Row = std::vector<std::string>;

} // namespace

TEST_CASE("a plain CSV file gives its header and rows with their lines") {
  TempDir dir;
  const Table t = readText(dir, "subject,display,score\nlf01,light_field,100\nm01,monitor_2d,60\n");
  CHECK(t.columns() == Row{"subject", "display", "score"});
  REQUIRE(t.rowCount() == 2);
  CHECK(row(t, 0) == Row{"lf01", "light_field", "100"});
  CHECK(row(t, 1) == Row{"m01", "monitor_2d", "60"});
  CHECK(t.origin(0).line == 2);
  CHECK(t.origin(1).line == 3);
  CHECK(t.location(1) == (dir.path() / "t.csv").string() + ":3");
}

TEST_CASE("the last record may end without a line break") {
  TempDir dir;
  const Table t = readText(dir, "a,b\n1,2\n3,4");
  REQUIRE(t.rowCount() == 2);
  CHECK(row(t, 1) == Row{"3", "4"});
}

TEST_CASE("CRLF line breaks are accepted and not kept in the last field") {
  TempDir dir;
  const Table t = readText(dir, "a,b\r\n1,2\r\n3,4\r\n");
  CHECK(t.columns() == Row{"a", "b"});
  REQUIRE(t.rowCount() == 2);
  CHECK(row(t, 0) == Row{"1", "2"});
  CHECK(row(t, 1) == Row{"3", "4"});
  CHECK(t.origin(1).line == 3);
}

TEST_CASE("a CR that ends the file ends the last record") {
  TempDir dir;
  const Table t = readText(dir, "a,b\r\n1,2\r");
  REQUIRE(t.rowCount() == 1);
  CHECK(row(t, 0) == Row{"1", "2"});
  CHECK(row(readText(dir, "a,b\r\n1,\"2\"\r"), 0) == Row{"1", "2"});
}

TEST_CASE("a lone CR ends a record, as in old Mac files and as R and pandas read them") {
  TempDir dir;
  const Table t = readText(dir, "g,v\ra,1\rb,2\r\"c\rd\",3\r");
  CHECK(t.columns() == Row{"g", "v"});
  REQUIRE(t.rowCount() == 3);
  CHECK(row(t, 1) == Row{"b", "2"});
  CHECK(row(t, 2) == Row{"c\rd", "3"}); // quoted, a CR is the field's
  CHECK(t.origin(1).line == 3);
  CHECK(t.origin(2).line == 4);
  // Mixed with LF and CRLF, each break counts once.
  const Table mixed = readText(dir, "g,v\ra,1\nb,2\r\nc,3\r");
  REQUIRE(mixed.rowCount() == 3);
  CHECK(row(mixed, 2) == Row{"c", "3"});
  CHECK(mixed.origin(2).line == 4);
}

TEST_CASE("a file may mix LF and CRLF records") {
  TempDir dir;
  const Table t = readText(dir, "a,b\n1,2\r\n3,4");
  REQUIRE(t.rowCount() == 2);
  CHECK(row(t, 0) == Row{"1", "2"});
  CHECK(row(t, 1) == Row{"3", "4"});
}

TEST_CASE("a UTF-8 byte-order mark at the start is skipped") {
  TempDir dir;
  const Table t = readText(dir, "\xEF\xBB\xBFsubject,score\nx,1\n");
  CHECK(t.columns() == Row{"subject", "score"});
  CHECK(t.findColumn("subject").has_value());
}

TEST_CASE("non-ASCII UTF-8 text is kept byte for byte") {
  TempDir dir;
  const Table t = readText(dir, "name,v\nBrown\xE2\x80\x93"
                                "Forsythe,1\n");
  CHECK(t.cell(0, 0) == "Brown\xE2\x80\x93"
                        "Forsythe");
}

TEST_CASE("quoted fields hold commas, doubled quotes and line breaks") {
  TempDir dir;
  const Table t = readText(dir, "id,note,v\n"
                                "1,\"a, b\",2\n"
                                "2,\"say \"\"hi\"\"\",3\n"
                                "3,\"two\nlines\",4\n"
                                "4,\"crlf\r\ninside\",5\n"
                                "5,\"\",6\n"
                                "6,\"\"\"\",7\n");
  REQUIRE(t.rowCount() == 6);
  CHECK(row(t, 0) == Row{"1", "a, b", "2"});
  CHECK(row(t, 1) == Row{"2", "say \"hi\"", "3"});
  CHECK(row(t, 2) == Row{"3", "two\nlines", "4"});
  CHECK(row(t, 3) == Row{"4", "crlf\r\ninside", "5"});
  CHECK(row(t, 4) == Row{"5", "", "6"});
  CHECK(row(t, 5) == Row{"6", "\"", "7"});
  // Lines count the breaks inside quoted fields: each record's line is where it starts.
  CHECK(t.origin(2).line == 4);
  CHECK(t.origin(3).line == 6);
  CHECK(t.origin(4).line == 8);
  CHECK(t.origin(5).line == 9);
}

TEST_CASE("a quoted header name and a quoted last field at the end of the file are read") {
  TempDir dir;
  const Table t = readText(dir, "\"a,1\",b\n1,\"x\"");
  CHECK(t.columns() == Row{"a,1", "b"});
  CHECK(row(t, 0) == Row{"1", "x"});
}

TEST_CASE("empty fields, including a trailing one, are kept as empty cells") {
  TempDir dir;
  const Table t = readText(dir, "a,b,c\n,,\n1,,3\n4,5,\n");
  REQUIRE(t.rowCount() == 3);
  CHECK(row(t, 0) == Row{"", "", ""});
  CHECK(row(t, 1) == Row{"1", "", "3"});
  CHECK(row(t, 2) == Row{"4", "5", ""});
}

TEST_CASE("a header-only file has no rows") {
  TempDir dir;
  CHECK(readText(dir, "a,b\n").rowCount() == 0);
  CHECK(readText(dir, "a,b").rowCount() == 0);
}

TEST_CASE("a one-column file keeps empty lines as empty cells") {
  TempDir dir;
  const Table t = readText(dir, "v\n1\n\n3\n");
  REQUIRE(t.rowCount() == 3);
  CHECK(t.cell(1, 0).empty());
  CHECK(t.cell(2, 0) == "3");
}

TEST_CASE("fields written by appendCsvField read back unchanged") {
  TempDir dir;
  const std::vector<std::string> fields = {"plain", "a,b", "q\"q", "line\nbreak", "cr\rx", ""};
  const std::string text =
      depthcue::results::csvRecord(fields) + depthcue::results::csvRecord(fields);
  // The header must have distinct non-empty names, so use a numbered header.
  const Table t = readText(dir, "c1,c2,c3,c4,c5,c6\n" + text);
  REQUIRE(t.rowCount() == 2);
  CHECK(row(t, 0) == fields);
  CHECK(row(t, 1) == fields);
  CHECK(depthcue::results::csvRecord(std::vector<std::string>{"a", "b c", "\"x\""}) ==
        "a,b c,\"\"\"x\"\"\"\n");
}

TEST_CASE("an unterminated quote names the line where its record starts") {
  CHECK(errorOf("a,b\n1,2\n3,\"open\n\nmore\n") ==
        "bad.csv:3: field 2 ('b'): quoted field is not closed before the end of the file");
}

// The same mistake in a row and in the header: a header field has no column name to give.
TEST_CASE("a quote inside an unquoted field is an error naming the field") {
  const std::string why =
      "'\"' inside an unquoted field (quote the whole field and double its quotes)";
  CHECK(errorOf("a,b\n1,2\n3,ab\"c\n") == "bad.csv:3: field 2 ('b'): " + why);
  CHECK(errorOf("a,b\"c\n1,2\n") == "bad.csv:1: field 2: " + why);
}

TEST_CASE("text after a closing quote is an error") {
  CHECK(errorOf("a,b\n\"x\"y,2\n") == "bad.csv:2: field 1 ('a'): text after the closing quote");
  CHECK(errorOf("a,b\n1,\"x\" \n") == "bad.csv:2: field 2 ('b'): text after the closing quote");
}

TEST_CASE("a row with too many or too few fields is an error naming its line") {
  CHECK(errorOf("a,b,c\n1,2,3\n1,2\n") == "bad.csv:3: row has 2 fields, the header has 3");
  CHECK(errorOf("a,b,c\n1,2,3,4\n") == "bad.csv:2: row has 4 fields, the header has 3");
  CHECK(errorOf("a,b\n1,\"x\ny\"\n5\n") == "bad.csv:4: row has 1 field, the header has 2");
}

TEST_CASE("an empty line in the middle of a file of several columns is an error") {
  CHECK(errorOf("a,b\n1,2\n\n3,4\n") == "bad.csv:3: empty line: the header has 2 fields");
  CHECK(errorOf("a,b\n1,2\r\n\r\n3,4\r\n") == "bad.csv:3: empty line: the header has 2 fields");
  CHECK(errorOf("a,b\n1,2\n\n\n3,4\n\n") == "bad.csv:3: empty line: the header has 2 fields");
}

TEST_CASE("blank lines at the end of a file are not rows") {
  TempDir dir;
  for (const char* text : {"a,b\n1,2\n\n", "a,b\n1,2\r\n\r\n", "a,b\n1,2\n\n\r\n\n"}) {
    const Table t = readText(dir, text);
    REQUIRE(t.rowCount() == 1);
    CHECK(row(t, 0) == Row{"1", "2"});
    CHECK(t.origin(0).line == 2);
  }
}

TEST_CASE("a quoted field with a line break is escaped in messages, so they stay one line") {
  CHECK(errorOf("\"r\nt\",x,\"r\nt\"\n1,2,3\n") ==
        "bad.csv:1: header field 3: duplicate column name 'r\\nt' (also field 1)");
  // A lone CR is a line break, in a quoted field too: the header spans lines 1-2.
  CHECK(errorOf("\"a\rb\",c\n1,\"x\"y\n") ==
        "bad.csv:3: field 2 ('c'): text after the closing quote");
  CHECK(errorOf("\"a\rb\",c\n\"x\"y,1\n") ==
        "bad.csv:3: field 1 ('a\\rb'): text after the closing quote");
}

TEST_CASE("a file read in one go keeps its last byte and the exact content") {
  TempDir dir;
  // Sizes around the 64 KiB block boundary, without and with a final line break.
  for (const std::size_t size : {std::size_t{65535}, std::size_t{65536}, std::size_t{65537}}) {
    std::string text = "v\n";
    while (text.size() < size - 1) {
      text += "7\n";
    }
    text.resize(size - 1);
    text += '9';
    const Table t = readText(dir, text);
    REQUIRE(t.rowCount() > 0);
    CHECK(t.cell(t.rowCount() - 1, 0).back() == '9');
  }
}

TEST_CASE("an empty file is an error") {
  CHECK(errorOf("") == "bad.csv:1: empty file: expected a header row");
  CHECK(errorOf("\xEF\xBB\xBF") == "bad.csv:1: empty file: expected a header row");
}

TEST_CASE("an empty or duplicate column name is an error") {
  CHECK(errorOf("a,,c\n1,2,3\n") ==
        "bad.csv:1: header field 2 is empty: every column needs a name");
  CHECK(errorOf("\n") == "bad.csv:1: header field 1 is empty: every column needs a name");
  CHECK(errorOf("rt,x,rt\n1,2,3\n") ==
        "bad.csv:1: header field 3: duplicate column name 'rt' (also field 1)");
}

TEST_CASE("a file that cannot be opened is an IoError naming it") {
  TempDir dir;
  const std::string missing = (dir.path() / "nope.csv").string();
  CHECK(messageOf<IoError>([&] { readCsvFile(missing); }) ==
        missing + ": cannot open: No such file or directory");
}

TEST_CASE("a large file with quoted fields keeps every value") {
  // Enough rows to cross any internal block boundary; values are checked against the
  // formula that wrote them.
  TempDir dir;
  std::string text = "i,label,x\n";
  for (int i = 0; i < 20000; ++i) {
    text +=
        std::to_string(i) + ",\"l," + std::to_string(i % 7) + "\"," + std::to_string(i * 3) + "\n";
  }
  const Table t = readText(dir, text);
  REQUIRE(t.rowCount() == 20000);
  for (std::size_t r = 0; r < t.rowCount(); r += 997) {
    CHECK(t.cell(r, 0) == std::to_string(r));
    CHECK(t.cell(r, 1) == "l," + std::to_string(r % 7));
    CHECK(*t.number(r, 2) == static_cast<double>(r * 3));
    CHECK(t.origin(r).line == r + 2);
  }
}

namespace {

// A header of `width` distinct names c0,c1,...
std::string wideHeader(std::size_t width) {
  std::string header;
  for (std::size_t i = 0; i < width; ++i) {
    header += (i == 0 ? "c" : ",c") + std::to_string(i);
  }
  return header;
}

} // namespace

TEST_CASE("a wide header over many blank lines is read without reserving for every line") {
  // 100 000 columns over 1 000 000 trailing line breaks: reserving (lines + 1) x width cells
  // asked for 1.6 TB and ended in std::bad_alloc; read as it comes, it is a table of no rows.
  const Table table = depthcue::results::parseCsv(
      wideHeader(100'000) + "\n" + std::string(1'000'000, '\n'), "wide.csv");
  CHECK(table.columnCount() == 100'000);
  CHECK(table.rowCount() == 0);
}

TEST_CASE("a duplicate among 100 000 column names is found and named") {
  // Compared pairwise this took 25 s (issue 18); a hash map of names takes milliseconds. Time
  // is not asserted here (timings belong in benchmarks): the behaviour is.
  CHECK(errorOf(wideHeader(100'000) + ",c7\n") ==
        "bad.csv:1: header field 100001: duplicate column name 'c7' (also field 8)");
}

TEST_CASE("a results CSV that is a FIFO or a device is refused at once") {
  TempDir dir;
  const std::string fifo = (dir.path() / "pipe.csv").string();
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  CHECK(errorInChild([&] { readCsvFile(fifo); }) == fifo + ": not a regular file (a FIFO)");
  CHECK(errorInChild([&] { readCsvFile("/dev/zero"); }) ==
        "/dev/zero: not a regular file (a character device)");
  CHECK(errorInChild([&] { readCsvFile(dir.path()); }) ==
        dir.path().string() + ": not a regular file (a directory)");
}
