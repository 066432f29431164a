#include "message_of.hpp"
#include "temp_files.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/results/csv_reader.hpp"
#include "depthcue/results/pooling.hpp"
#include "depthcue/results/row_selection.hpp"

#include <catch2/catch.hpp>

using depthcue::InputError;
using depthcue::UsageError;
using namespace depthcue::results;
using depthcue::test::messageOf;
using depthcue::test::TempDir;

namespace {

template <typename Work>
std::string inputErrorOf(const TempDir& dir, Work&& work) {
  return dir.withoutPath(messageOf<InputError>(std::forward<Work>(work)));
}

std::vector<std::size_t> allRows(const Table& t) {
  std::vector<std::size_t> rows(t.rowCount());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    rows[i] = i;
  }
  return rows;
}

} // namespace

TEST_CASE("numbers parse exactly and missing cells are counted, never read as 0") {
  TempDir dir;
  const Table t = readCsvFile(dir.write("n.csv", "rt\n0.1\n\nNA\n-2.5e3\n+4\n1e-320\n"));
  const NumericColumn column = numericColumn(t, allRows(t), t.columnIndex("rt"));
  CHECK(column.missing == 2);
  REQUIRE(column.values.size() == 4);
  CHECK(column.values[0] == 0.1); // the double nearest 0.1, as the compiler parses it
  CHECK(column.values[1] == -2500.0);
  CHECK(column.values[2] == 4.0);
  CHECK(column.values[3] == 1e-320);
  CHECK(column.rows == std::vector<std::size_t>{0, 3, 4, 5});
  CHECK_FALSE(t.number(1, 0).has_value());
  CHECK_FALSE(t.number(2, 0).has_value());
}

TEST_CASE("a non-numeric value is an error naming file, line and column") {
  TempDir dir;
  const std::string path = dir.write("n.csv", "subject,rt\na,1\n\"b\nb\",2\nc,abc\nd,nan\ne, 3\n");
  const Table t = readCsvFile(path);
  const std::size_t rt = t.columnIndex("rt");
  CHECK(inputErrorOf(dir, [&] {
          numericColumn(t, {0, 1, 2}, rt);
        }) == "n.csv:5: column 'rt': 'abc' is not a number");
  CHECK(inputErrorOf(dir, [&] { t.number(3, rt); }) ==
        "n.csv:6: column 'rt': 'nan' is not a number");
  CHECK(*t.number(1, rt) == 2.0);
}

TEST_CASE("blanks around a number are read past, as R and pandas read them") {
  TempDir dir;
  const Table t = readCsvFile(dir.write("b.csv", "rt\n 3\n4\t\n \t \n NA \n5 5\n"));
  CHECK(*t.number(0, 0) == 3.0);
  CHECK(*t.number(1, 0) == 4.0);
  CHECK_FALSE(t.number(2, 0).has_value()); // blanks alone: empty
  CHECK_FALSE(t.number(3, 0).has_value());
  CHECK(inputErrorOf(dir, [&] { t.number(4, 0); }) ==
        "b.csv:6: column 'rt': '5 5' is not a number");
}

TEST_CASE("a number beyond a double's range is named so, not called 'not a number'") {
  TempDir dir;
  const Table t = readCsvFile(dir.write("r.csv", "rt\n1e400\n-1e-400\n1e-320\n"));
  CHECK(inputErrorOf(dir, [&] { t.number(0, 0); }) ==
        "r.csv:2: column 'rt': '1e400' is out of double range (nonzero magnitudes from 4.9e-324 "
        "to 1.8e308)");
  CHECK(inputErrorOf(dir, [&] { t.number(1, 0); }) ==
        "r.csv:3: column 'rt': '-1e-400' is out of double range (nonzero magnitudes from "
        "4.9e-324 to 1.8e308)");
  CHECK(*t.number(2, 0) == 1e-320); // subnormal, but a double
}

TEST_CASE("a huge bad cell is cut short in its message") {
  TempDir dir;
  const std::string cell = "1" + std::string(20'000'000, 'x');
  const Table t = readCsvFile(dir.write("h.csv", "rt\n" + cell + "\n"));
  const std::string message = inputErrorOf(dir, [&] { t.number(0, 0); });
  CHECK(message.size() < 200);
  CHECK(message == "h.csv:2: column 'rt': '1" + std::string(39, 'x') +
                       "...' (20000001 bytes) is not a number");
}

TEST_CASE("a sign after a '+' is not a number") {
  TempDir dir;
  const std::string path = dir.write("s.csv", "rt\n+-5\n++5\n+\n-5\n+5\n");
  const Table t = readCsvFile(path);
  CHECK(inputErrorOf(dir, [&] { t.number(0, 0); }) ==
        "s.csv:2: column 'rt': '+-5' is not a number");
  CHECK(inputErrorOf(dir, [&] { t.number(1, 0); }) ==
        "s.csv:3: column 'rt': '++5' is not a number");
  CHECK(inputErrorOf(dir, [&] { t.number(2, 0); }) == "s.csv:4: column 'rt': '+' is not a number");
  CHECK(*t.number(3, 0) == -5.0);
  CHECK(*t.number(4, 0) == 5.0);
  CHECK_FALSE(parseNumber("+-5").has_value());
  CHECK_FALSE(parseNumber("-+5").has_value());
}

TEST_CASE("cell and column text with line breaks is escaped in messages, so they stay one line") {
  TempDir dir;
  const Table t = readCsvFile(dir.write("q.csv", "\"r\nt\",b\n\"1\n2\",x\n"));
  CHECK(inputErrorOf(dir, [&] { t.number(0, 0); }) ==
        "q.csv:3: column 'r\\nt': '1\\n2' is not a number"); // the header spans lines 1-2
  CHECK(inputErrorOf(dir, [&] { t.columnIndex("a\r\x01"); }) ==
        "unknown column 'a\\r\\x01' in q.csv (columns: r\\nt, b)");
}

TEST_CASE("pooled tables with the same names but a repeated one differ in size") {
  TempDir dir;
  Table a = readCsvFile(dir.write("a.csv", "s,v\nx,1\n"));
  Table b;
  Table::Builder build{b};
  build.addFile("b.csv");
  build.setColumns({"s", "v", "v"});
  const std::vector<Table> tables = {a, b};
  CHECK(inputErrorOf(dir, [&] { poolTables(tables); }) ==
        "b.csv:1: header differs from a.csv: 3 columns instead of 2");
}

TEST_CASE("an unknown column is an error naming the file and the known columns") {
  TempDir dir;
  const std::string file = dir.write("a.csv", "subject,rt\na,1\n");
  CHECK(inputErrorOf(dir, [&] { readCsvFile(file).columnIndex("time"); }) ==
        "unknown column 'time' in a.csv (columns: subject, rt)");
}

TEST_CASE("pooling concatenates rows and remembers each row's file and line") {
  TempDir dir;
  const std::vector<std::string> paths = {
      dir.write("a.csv", "subject,display,v\ns1,lf,1\ns2,lf,2\n"),
      dir.write("b.csv", "v,subject,display\n3,s3,2d\n\"4\",\"s\n4\",2d\n5,s5,2d\n")};
  const Table t = poolCsvFiles(paths);
  CHECK(t.columns() == std::vector<std::string>{"subject", "display", "v"});
  REQUIRE(t.rowCount() == 5);
  CHECK(t.files() == paths);
  // b.csv's columns come in another order; cells follow the first file's order.
  CHECK(t.cell(2, 0) == "s3");
  CHECK(t.cell(2, 1) == "2d");
  CHECK(t.cell(2, 2) == "3");
  CHECK(t.cell(3, 0) == "s\n4");
  CHECK(dir.withoutPath(t.location(0)) == "a.csv:2");
  CHECK(dir.withoutPath(t.location(3)) == "b.csv:3");
  CHECK(dir.withoutPath(t.location(4)) == "b.csv:5");
}

TEST_CASE("pooled errors name the file the row came from") {
  TempDir dir;
  const std::vector<std::string> paths = {dir.write("a.csv", "s,v\nx,1\n"),
                                          dir.write("b.csv", "s,v\ny,2\nz,oops\n")};
  const Table t = poolCsvFiles(paths);
  CHECK(inputErrorOf(dir, [&] { numericColumn(t, allRows(t), 1); }) ==
        "b.csv:3: column 'v': 'oops' is not a number");
  CHECK(inputErrorOf(dir, [&] { t.columnIndex("rt"); }) ==
        "unknown column 'rt' in a.csv, b.csv (columns: s, v)");
}

TEST_CASE("pooling files whose headers disagree says which file differs and how") {
  TempDir dir;
  const std::vector<std::string> paths = {
      dir.write("a.csv", "subject,display,v\ns1,lf,1\n"),
      dir.write("b.csv", "subject,display,v\ns2,lf,1\n"),
      dir.write("c.csv", "subject,screen,v,extra\ns3,lf,1,0\n")};
  CHECK(inputErrorOf(dir, [&] { poolCsvFiles(paths); }) ==
        "c.csv:1: header differs from a.csv: missing column 'display', extra column 'screen', "
        "extra column 'extra'");
  const std::vector<std::string> fewer = {paths[0], dir.write("d.csv", "subject,v\ns,1\n")};
  CHECK(inputErrorOf(dir, [&] { poolCsvFiles(fewer); }) ==
        "d.csv:1: header differs from a.csv: missing column 'display'");
}

TEST_CASE("a malformed file in a pool is reported with its own name") {
  TempDir dir;
  const std::vector<std::string> paths = {dir.write("a.csv", "s,v\nx,1\n"),
                                          dir.write("b.csv", "s,v\ny\n")};
  CHECK(inputErrorOf(dir, [&] { poolCsvFiles(paths); }) ==
        "b.csv:2: row has 1 field, the header has 2");
}

TEST_CASE("pooling no files is a usage error") {
  CHECK_THROWS_AS(poolCsvFiles(std::vector<std::string>{}), UsageError);
}

TEST_CASE("filters keep the rows where every COLUMN=VALUE holds") {
  TempDir dir;
  const Table t = readCsvFile(dir.write("f.csv", "subject,display,method,v\n"
                                                 "s1,lf,xray,1\n"
                                                 "s1,lf,mip,2\n"
                                                 "s2,2d,xray,3\n"
                                                 "s2,2d,mip,4\n"
                                                 "s3,lf,xray,5\n"));
  CHECK(selectRows(t, {}) == std::vector<std::size_t>{0, 1, 2, 3, 4});
  CHECK(selectRows(t, {parseRowFilter("method=xray")}) == std::vector<std::size_t>{0, 2, 4});
  CHECK(selectRows(t, {parseRowFilter("method=xray"), parseRowFilter("display=lf")}) ==
        std::vector<std::size_t>{0, 4});
  CHECK(selectRows(t, {parseRowFilter("display=stereo")}).empty());
  CHECK(inputErrorOf(dir, [&] { selectRows(t, {parseRowFilter("screen=lf")}); }) ==
        "unknown column 'screen' in f.csv (columns: subject, display, method, v)");
}

TEST_CASE("a filter splits at the first '=' and needs a column name") {
  const RowFilter f = parseRowFilter("note=a=b");
  CHECK(f.column == "note");
  CHECK(f.value == "a=b");
  CHECK(parseRowFilter("note=").value.empty());
  CHECK(messageOf<UsageError>([] { parseRowFilter("display"); }) ==
        "--where 'display': expected COLUMN=VALUE");
  CHECK_THROWS_AS(parseRowFilter("=lf"), UsageError);
}

TEST_CASE("grouping keeps groups in order of first appearance and sets missing levels apart") {
  TempDir dir;
  const Table t = readCsvFile(dir.write("g.csv", "display,v\n"
                                                 "monitor_2d,1\n"
                                                 "light_field,2\n"
                                                 ",3\n"
                                                 "monitor_2d,4\n"
                                                 "NA,5\n"
                                                 "stereo,6\n"));
  const Grouping g = groupRows(t, allRows(t), 0);
  REQUIRE(g.groups.size() == 3);
  CHECK(g.groups[0].level == "monitor_2d");
  CHECK(g.groups[0].rows == std::vector<std::size_t>{0, 3});
  CHECK(g.groups[1].level == "light_field");
  CHECK(g.groups[1].rows == std::vector<std::size_t>{1});
  CHECK(g.groups[2].level == "stereo");
  CHECK(g.missing == std::vector<std::size_t>{2, 4});

  // Grouping a selection only sees the selected rows.
  const Grouping some = groupRows(t, {1, 5}, 0);
  REQUIRE(some.groups.size() == 2);
  CHECK(some.groups[0].level == "light_field");
}

TEST_CASE("a copied table stays valid after the original is gone") {
  TempDir dir;
  Table copy;
  {
    const Table t = readCsvFile(dir.write("c.csv", "a\n\"x\"\"y\"\n"));
    copy = t;
  }
  CHECK(copy.cell(0, 0) == "x\"y");
}
