// analyze --crosstab's report: the counts of two columns' levels, chi-squared, Fisher and
// prop.test, against R 4.2.2 on the same rows (numbers in the comments).
#include "depthcue/core/error.hpp"
#include "depthcue/reports/crosstab.hpp"
#include "depthcue/results/csv_reader.hpp"

#include <catch2/catch.hpp>
#include <string>

using namespace depthcue;
using reports::CrosstabReport;
using reports::Format;

namespace {

// 12 of 16 correct on the light field, 5 of 14 on the monitor, in file order monitor first
// and with the answers 1 before 0, so the table's order is R's, not the file's.
std::string answers() {
  std::string csv = "display,correct,subject\n";
  for (int i = 0; i < 14; ++i) {
    csv += std::string("monitor,") + (i < 5 ? "1" : "0") + ",s" + std::to_string(i % 4) + "\n";
  }
  for (int i = 0; i < 16; ++i) {
    csv += std::string("light_field,") + (i < 12 ? "1" : "0") + ",s" + std::to_string(i % 4) + "\n";
  }
  csv += "light_field,NA,s1\n";
  return csv;
}

CrosstabReport reportOf(const std::string& csv, bool yates = true) {
  reports::CrosstabRequest request{"display", "correct", yates};
  return reports::crosstabReport(results::parseCsv(csv, "t.csv"), request, {});
}

} // namespace

TEST_CASE("crosstab counts the levels sorted as R's table() and runs the three tests") {
  const CrosstabReport r = reportOf(answers());
  CHECK(r.rowLevels == std::vector<std::string>{"light_field", "monitor"});
  CHECK(r.columnLevels == std::vector<std::string>{"0", "1"});
  CHECK(r.counts == analysis::CountTable{{4, 12}, {9, 5}});
  CHECK(r.excludedMissing == 1);
  // R: chisq.test(matrix(c(4, 9, 12, 5), 2)): X-squared = 3.2294, df = 1, p-value = 0.07233
  CHECK(r.chiSquare.yates);
  CHECK(r.chiSquare.statistic == Approx(3.2294360051712996).epsilon(1e-13));
  CHECK(r.chiSquare.p == Approx(0.072325593207496167).epsilon(1e-12));
  // R: fisher.test(matrix(c(4, 9, 12, 5), 2))$p.value = 0.063358379289887246
  REQUIRE(r.fisher);
  CHECK(r.fisher->p == Approx(0.063358379289887246).epsilon(1e-13));
  // R: prop.test(c(12, 5), c(16, 14)): 0.75 and 0.357, 95 % CI [-0.0027632, 0.78848]
  REQUIRE(r.proportions);
  CHECK(r.proportions->p1 == 0.75);
  CHECK(r.proportions->ciLow == Approx(-0.0027631640962389459).epsilon(1e-12));
  CHECK(r.proportions->ciHigh == Approx(0.7884774498105247).epsilon(1e-13));
  const std::string text = reports::render(r, Format::Text);
  CHECK_THAT(text, Catch::StartsWith("Counts of display (rows) by correct (columns): 31 rows "
                                     "from 1 file\n\ndisplay \\ correct   0   1  total\n"
                                     "light_field         4  12     16\n"));
  CHECK_THAT(text, Catch::Contains("\nPearson's chi-squared test with Yates's continuity "
                                   "correction: X-squared = 3.22944, df = 1, p = 0.072326\n"));
  CHECK_THAT(text, Catch::Contains("\nproportion of correct = 1: light_field 0.75, monitor "
                                   "0.357143; difference 0.392857"));
  CHECK_THAT(text, Catch::Contains("\nAPA: chi^2(1, N = 30) = 3.23, p = .072\n"));
  const std::string json = reports::render(r, Format::Json);
  CHECK_THAT(json, Catch::Contains("\"counts\": [\n    [4, 12],\n    [9, 5]\n  ],"));
  CHECK_THAT(json, Catch::Contains("\"fisher_note\": null"));
  const results::Table csv = results::parseCsv(reports::render(r, Format::Csv), "out.csv");
  CHECK(csv.rowCount() == 7); // 4 counts, chi-squared, Fisher, the proportion difference
  CHECK_THAT(reports::render(r, Format::Markdown),
             Catch::Contains("| display \\ correct | 0 | 1 | total |"));
}

TEST_CASE("crosstab without the correction and with more than two levels") {
  // R: chisq.test(matrix(c(4, 9, 12, 5), 2), correct = FALSE): X-squared = 4.693
  CHECK(reportOf(answers(), false).chiSquare.statistic ==
        Approx(4.6929541047188117).epsilon(1e-13));
  std::string three = answers() + "stereo,1,s1\nstereo,1,s2\nstereo,0,s3\n";
  const CrosstabReport r = reportOf(three);
  CHECK(r.rowLevels.size() == 3);
  CHECK(!r.chiSquare.yates);
  CHECK(!r.proportions);
  REQUIRE(r.fisher);
  CHECK(!r.fisher->oddsRatio);
  CHECK_THAT(reports::render(r, Format::Text),
             Catch::Contains("smallest expected count 1.27273: below 5 the chi-squared "
                             "approximation may be poor (Fisher's test is exact)\n"));
}

TEST_CASE("crosstab sorts numbers as numbers and anything else, nan included, as text") {
  const CrosstabReport numbers = reportOf("display,correct\n10,1\n9,0\n10,0\n9,1\n");
  CHECK(numbers.rowLevels == std::vector<std::string>{"9", "10"});
  const CrosstabReport text = reportOf("display,correct\nnan,1\n9,0\nnan,0\n9,1\n");
  CHECK(text.rowLevels == std::vector<std::string>{"9", "nan"});
}

TEST_CASE("crosstab names a column with one level") {
  CHECK_THROWS_WITH(reportOf("display,correct\nlf,1\nmon,1\n"),
                    "--crosstab: 'correct' has 1 level in the selected rows ('1'); a table of "
                    "counts needs at least two");
}
