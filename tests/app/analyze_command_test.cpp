#include "run_command.hpp"
#include "temp_files.hpp"

#include "depthcue/results/csv_reader.hpp"

#include <algorithm>
#include <boost/math/distributions/fisher_f.hpp>
#include <catch2/catch.hpp>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <random>
#include <regex>
#include <string>
#include <vector>

using depthcue::test::lineCount;
using depthcue::test::runDepthcue;
using depthcue::test::TempDir;

namespace {

const std::string exampleFile =
    std::string(DEPTHCUE_SOURCE_DIR) + "/examples/results/rotating_cylinder.csv";

// The number after "key": in a JSON text (the first occurrence at or after `from`).
double jsonNumber(const std::string& json, const std::string& key, std::size_t from = 0) {
  const std::string needle = "\"" + key + "\": ";
  const std::size_t at = json.find(needle, from);
  REQUIRE(at != std::string::npos);
  const char* begin = json.data() + at + needle.size();
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(begin, json.data() + json.size(), value);
  REQUIRE(ec == std::errc{});
  return value;
}

std::string jsonRaw(const std::string& json, const std::string& key, std::size_t from = 0) {
  const std::string needle = "\"" + key + "\": ";
  const std::size_t at = json.find(needle, from);
  REQUIRE(at != std::string::npos);
  const std::size_t begin = at + needle.size();
  return json.substr(begin, json.find_first_of(",}\n", begin) - begin);
}

// The example's values, written out by hand from the study (X-ray/MIP per light-field
// subject, MIP/X-ray per 2D subject).
const std::vector<double> lightField = {100, 95, 100, 75, 80, 70, 75, 75, 100, 100};
const std::vector<double> monitor2d = {60, 40, 55, 55, 50, 50, 65, 70, 50, 60, 50, 70};

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) {
    s += x;
  }
  return s / static_cast<double>(v.size());
}

// F of two groups from the difference of means (SS_between = n1 n2 / N (m1 - m2)^2), a
// different route from the ANOVA's sum over groups.
double twoGroupF(const std::vector<double>& a, const std::vector<double>& b) {
  const double n1 = static_cast<double>(a.size()), n2 = static_cast<double>(b.size());
  const double ma = mean(a), mb = mean(b);
  double ssw = 0;
  for (double x : a) {
    ssw += (x - ma) * (x - ma);
  }
  for (double x : b) {
    ssw += (x - mb) * (x - mb);
  }
  const double ssb = n1 * n2 / (n1 + n2) * (ma - mb) * (ma - mb);
  return ssb / (ssw / (n1 + n2 - 2));
}

std::vector<double> absDeviations(const std::vector<double>& v, double centre) {
  std::vector<double> d;
  for (double x : v) {
    d.push_back(std::abs(x - centre));
  }
  return d;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

} // namespace

TEST_CASE("the bundled rotating-cylinder example holds the study's means") {
  CHECK(mean(lightField) == 87.0);
  CHECK(mean(monitor2d) == 56.25);
  const auto result = runDepthcue({"analyze", exampleFile, "--dv", "percent_correct", "--factor",
                                   "display", "--format", "json"});
  REQUIRE(result.exitCode == 0);
  const std::size_t lf = result.out.find("\"name\": \"light_field\"");
  const std::size_t m2 = result.out.find("\"name\": \"monitor_2d\"");
  REQUIRE(lf != std::string::npos);
  REQUIRE(m2 != std::string::npos);
  CHECK(lf < m2); // groups in order of first appearance
  CHECK(jsonNumber(result.out, "n", lf) == 10);
  CHECK(jsonNumber(result.out, "mean", lf) == 87.0);
  CHECK(jsonNumber(result.out, "n", m2) == 12);
  CHECK(jsonNumber(result.out, "mean", m2) == 56.25);
}

TEST_CASE("the example's ANOVA matches sums of squares worked out by hand") {
  // By hand: light field deviations from 87 are 13, 8, 13, -12, -7, -17, -12, -12, 13, 13, so
  // SS = 4*169 + 64 + 3*144 + 49 + 289 = 1510; the 2D deviations from 56.25 give 906.25.
  // SS_within = 2416.25 on 20 df; SS_between = (10*12/22) * 30.75^2 = 113467.5 / 22.
  const double ssWithin = 2416.25;
  const double ssBetween = 113467.5 / 22.0;
  const double f = ssBetween / (ssWithin / 20.0);
  CHECK(f == Approx(twoGroupF(lightField, monitor2d)).epsilon(1e-14));
  const double p = boost::math::cdf(boost::math::complement(boost::math::fisher_f(1, 20), f));

  const auto result = runDepthcue({"analyze", exampleFile, "--dv", "percent_correct", "--factor",
                                   "display", "--format", "json"});
  REQUIRE(result.exitCode == 0);
  const std::string& j = result.out;
  CHECK(jsonNumber(j, "df_between") == 1);
  CHECK(jsonNumber(j, "df_within") == 20);
  CHECK(jsonNumber(j, "ss_between") == Approx(ssBetween).epsilon(1e-13));
  CHECK(jsonNumber(j, "ss_within") == Approx(ssWithin).epsilon(1e-13));
  CHECK(jsonNumber(j, "ms_between") == Approx(ssBetween).epsilon(1e-13));
  CHECK(jsonNumber(j, "ms_within") == Approx(ssWithin / 20).epsilon(1e-13));
  CHECK(jsonNumber(j, "f") == Approx(f).epsilon(1e-13));
  CHECK(jsonNumber(j, "p") == Approx(p).epsilon(1e-10));
  CHECK(jsonNumber(j, "eta2") == Approx(ssBetween / (ssBetween + ssWithin)).epsilon(1e-13));
  CHECK(jsonNumber(j, "r2") == Approx(ssBetween / (ssBetween + ssWithin)).epsilon(1e-13));
  CHECK(
      jsonNumber(j, "omega2") ==
      Approx((ssBetween - ssWithin / 20) / (ssBetween + ssWithin + ssWithin / 20)).epsilon(1e-13));
  CHECK(jsonNumber(j, "resid_sd") == Approx(std::sqrt(ssWithin / 20)).epsilon(1e-13));
  // Descriptives: SD from the hand-computed SS, SEM, and the t-based interval.
  const std::size_t lf = j.find("\"name\": \"light_field\"");
  CHECK(jsonNumber(j, "sd", lf) == Approx(std::sqrt(1510.0 / 9)).epsilon(1e-13));
  CHECK(jsonNumber(j, "sem", lf) == Approx(std::sqrt(1510.0 / 9 / 10)).epsilon(1e-13));
  // t(0.975, 9) = 2.2621571627409915 (published tables give 2.262157).
  CHECK(jsonNumber(j, "ci_low", lf) ==
        Approx(87 - 2.2621571627409915 * std::sqrt(1510.0 / 90)).epsilon(1e-9));
  CHECK(jsonNumber(j, "ci_high", lf) ==
        Approx(87 + 2.2621571627409915 * std::sqrt(1510.0 / 90)).epsilon(1e-9));
  CHECK(jsonNumber(j, "excluded_missing") == 0);
  CHECK(jsonRaw(j, "welch") == "null"); // only the ANOVA was asked for
}

TEST_CASE("Welch, Levene and Brown-Forsythe of --test all match independent computations") {
  const auto result = runDepthcue({"analyze", exampleFile, "--dv", "percent_correct", "--factor",
                                   "display", "--test", "all", "--format", "json"});
  REQUIRE(result.exitCode == 0);
  const std::string& j = result.out;
  // Welch with two groups is the square of Welch's t: F = d^2 / (s1^2/n1 + s2^2/n2), with the
  // Welch-Satterthwaite df.
  const double a = 1510.0 / 9 / 10, b = 906.25 / 11 / 12;
  const double welchF = 30.75 * 30.75 / (a + b);
  const double welchDf2 = (a + b) * (a + b) / (a * a / 9 + b * b / 11);
  const std::size_t w = j.find("\"welch\"");
  CHECK(jsonNumber(j, "f", w) == Approx(welchF).epsilon(1e-12));
  CHECK(jsonNumber(j, "df1", w) == 1);
  CHECK(jsonNumber(j, "df2", w) == Approx(welchDf2).epsilon(1e-12));
  CHECK(jsonNumber(j, "p", w) == Approx(boost::math::cdf(boost::math::complement(
                                            boost::math::fisher_f(1, welchDf2), welchF)))
                                     .epsilon(1e-9));
  const double leveneF = twoGroupF(absDeviations(lightField, mean(lightField)),
                                   absDeviations(monitor2d, mean(monitor2d)));
  const std::size_t l = j.find("\"levene\"");
  CHECK(jsonNumber(j, "f", l) == Approx(leveneF).epsilon(1e-12));
  CHECK(jsonNumber(j, "df2", l) == 20);
  const double bfF = twoGroupF(absDeviations(lightField, median(lightField)),
                               absDeviations(monitor2d, median(monitor2d)));
  const std::size_t bf = j.find("\"brown_forsythe\"");
  CHECK(jsonNumber(j, "f", bf) == Approx(bfF).epsilon(1e-12));
  CHECK(jsonNumber(j, "p", bf) ==
        Approx(boost::math::cdf(boost::math::complement(boost::math::fisher_f(1, 20), bfF)))
            .epsilon(1e-9));
}

TEST_CASE("text output shows descriptives above an ANOVA table in the familiar layout") {
  const auto result = runDepthcue(
      {"analyze", exampleFile, "--dv", "percent_correct", "--factor", "display", "--test", "all"});
  REQUIRE(result.exitCode == 0);
  const std::string& out = result.out;
  CHECK_THAT(out, Catch::StartsWith("percent_correct by display: 22 rows from 1 file\n"));
  CHECK_THAT(out, Catch::Matches(R"([\s\S]*\ndisplay +n +mean +sd +sem +95% CI low +95% CI high\n)"
                                 R"(light_field +10 +87 +12\.9529 +[\s\S]*)"));
  CHECK_THAT(out, Catch::Matches(R"([\s\S]*\n +Df +Sum Sq +Mean Sq +F value +Pr\(>F\)\n)"
                                 R"(display +1 +5157\.61 +5157\.61 +42\.6911 +[0-9.e-]+\n)"
                                 R"(Residuals +20 +2416\.25 +120\.81[23]\n[\s\S]*)"));
  CHECK_THAT(out, Catch::Contains("Welch's ANOVA"));
  CHECK_THAT(out, Catch::Contains("Levene (mean)"));
  CHECK_THAT(out, Catch::Contains("Brown-Forsythe (median)"));
  CHECK_THAT(out, Catch::EndsWith("Excluded for missing values (empty or NA): 0 rows\n"));
  CHECK(out.find("Df") > out.find("light_field")); // descriptives come first
}

TEST_CASE("missing values are excluded and counted, never read as 0") {
  TempDir dir;
  const std::string file = dir.write("m.csv", "subject,display,rt\n"
                                              "a,lf,10\n"
                                              "b,lf,\n"
                                              "c,lf,14\n"
                                              "d,2d,NA\n"
                                              "e,2d,20\n"
                                              "f,2d,24\n"
                                              "g,,99\n"
                                              "h,2d,22\n");
  const auto result =
      runDepthcue({"analyze", file, "--dv", "rt", "--factor", "display", "--format", "json"});
  REQUIRE(result.exitCode == 0);
  const std::string& j = result.out;
  CHECK(jsonNumber(j, "excluded_missing") == 3); // two empty/NA rt and one empty display
  const std::size_t lf = j.find("\"name\": \"lf\"");
  const std::size_t d2 = j.find("\"name\": \"2d\"");
  CHECK(jsonNumber(j, "n", lf) == 2);
  CHECK(jsonNumber(j, "mean", lf) == 12);
  CHECK(jsonNumber(j, "n", d2) == 3);
  CHECK(jsonNumber(j, "mean", d2) == 22);
  // SS_within = (4 + 4) + (4 + 4 + 0) = 16 on 3 df; SS_between = 2*3/5 * 100 = 120.
  CHECK(jsonNumber(j, "ss_within") == Approx(16).epsilon(1e-14));
  CHECK(jsonNumber(j, "ss_between") == Approx(120).epsilon(1e-14));

  const auto text = runDepthcue({"analyze", file, "--dv", "rt", "--factor", "display"});
  CHECK_THAT(text.out, Catch::EndsWith("Excluded for missing values (empty or NA): 3 rows\n"));
}

TEST_CASE("files are pooled and --where keeps only matching rows") {
  TempDir dir;
  const std::string a = dir.write("a.csv", "display,method,v\nlf,xray,1\nlf,mip,100\n2d,xray,3\n");
  const std::string b = dir.write("b.csv", "method,display,v\nxray,lf,2\nxray,2d,5\nmip,2d,100\n");
  const auto result = runDepthcue({"analyze", a, b, "--dv", "v", "--factor", "display", "--where",
                                   "method=xray", "--format", "json"});
  REQUIRE(result.exitCode == 0);
  const std::string& j = result.out;
  CHECK(jsonNumber(j, "rows") == 4);
  CHECK(jsonNumber(j, "mean", j.find("\"name\": \"lf\"")) == 1.5);
  CHECK(jsonNumber(j, "mean", j.find("\"name\": \"2d\"")) == 4);
  CHECK_THAT(j, Catch::Contains("\"files\": [\"" + a + "\", \"" + b + "\"]"));
  CHECK_THAT(j, Catch::Contains("\"where\": [{\"column\": \"method\", \"value\": \"xray\"}]"));
  // SS_between = 2*2/4 * 2.5^2 = 6.25; SS_within = 0.5 + 2 = 2.5 on 2 df.
  CHECK(jsonNumber(j, "f") == Approx(6.25 / 1.25).epsilon(1e-14));
}

TEST_CASE("zero within-group variance gives F = inf, written as the JSON string \"inf\"") {
  TempDir dir;
  const std::string file = dir.write("z.csv", "g,v\na,1\na,1\nb,2\nb,2\n");
  const auto result =
      runDepthcue({"analyze", file, "--dv", "v", "--factor", "g", "--format", "json"});
  REQUIRE(result.exitCode == 0);
  CHECK(jsonRaw(result.out, "f") == "\"inf\"");
  CHECK(jsonNumber(result.out, "p") == 0);
  const auto text = runDepthcue({"analyze", file, "--dv", "v", "--factor", "g"});
  CHECK_THAT(text.out, Catch::Contains(" Inf "));
}

TEST_CASE("a group of one value has null SD in JSON and NA in text") {
  TempDir dir;
  const std::string file = dir.write("one.csv", "g,v\na,1\nb,2\nb,4\n");
  const auto result =
      runDepthcue({"analyze", file, "--dv", "v", "--factor", "g", "--format", "json"});
  REQUIRE(result.exitCode == 0);
  CHECK(jsonRaw(result.out, "sd") == "null");
  CHECK(jsonRaw(result.out, "ci_low") == "null");
  // With --test all, Welch's refusal of a single-value group is a note, not a failure.
  const auto all = runDepthcue({"analyze", file, "--dv", "v", "--factor", "g", "--test", "all"});
  CHECK(all.exitCode == 0);
  CHECK_THAT(all.out, Catch::Contains("not computed: "));
  // Asked for alone, it is an error.
  const auto welch =
      runDepthcue({"analyze", file, "--dv", "v", "--factor", "g", "--test", "welch"});
  CHECK(welch.exitCode == 2);
  CHECK(lineCount(welch.err) == 1);
  CHECK_THAT(welch.err, Catch::Contains("single value"));
}

TEST_CASE("CSV output is one table that the reader's own rules accept") {
  const auto result = runDepthcue({"analyze", exampleFile, "--dv", "percent_correct", "--factor",
                                   "display", "--test", "welch", "--format", "csv"});
  REQUIRE(result.exitCode == 0);
  const std::string& out = result.out;
  CHECK_THAT(out, Catch::StartsWith("section,term,n,mean,sd,sem,ci_low,ci_high,df1,df2,sum_sq,"
                                    "mean_sq,f,p\ngroup,light_field,10,87,"));
  CHECK_THAT(out, Catch::Contains("\nanova,display,,,,,,,1,20,"));
  CHECK_THAT(out, Catch::Contains("\nanova,Residuals,,,,,,,20,,2416.25,120.8125,,\n"));
  CHECK_THAT(out, Catch::Contains("\nwelch,display,"));
  CHECK_THAT(out, Catch::EndsWith("\nexcluded_missing,,0,,,,,,,,,,,\n"));
  // The output is a well-formed CSV table for depthcue's own reader, numbers at 17 digits.
  const depthcue::results::Table table = depthcue::results::parseCsv(out, "out.csv");
  REQUIRE(table.rowCount() == 6);
  CHECK(table.cell(1, 1) == "monitor_2d");
  CHECK(*table.number(1, table.columnIndex("mean")) == 56.25);
  CHECK(*table.number(3, table.columnIndex("sum_sq")) == Approx(2416.25).epsilon(1e-15));
}

TEST_CASE("markdown output holds the same tables") {
  const auto result = runDepthcue({"analyze", exampleFile, "--dv", "percent_correct", "--factor",
                                   "display", "--format", "markdown"});
  REQUIRE(result.exitCode == 0);
  CHECK_THAT(result.out, Catch::Contains("| display | n | mean | sd | sem | 95% CI low | 95% CI "
                                         "high |\n| :--- | ---: |"));
  CHECK_THAT(result.out, Catch::Contains("| Residuals | 20 | 2416.25 |"));
}

TEST_CASE("a psychometric fit recovers parameters that the data determine exactly") {
  // Two levels with 2AFC proportions 0.75 and 0.9: a logistic with guess 0.5 passes through
  // both exactly, so the ML fit is psi(1) = 0.75 -> mu = 1 and psi(2) = 0.9 -> F = 0.8 ->
  // (2 - 1) / sigma = ln 4. The deviance is 0 and the threshold at 75 % is mu.
  std::string text = "subject,level,correct\n";
  for (int i = 0; i < 4; ++i) {
    text += "s1,1," + std::to_string(i < 3 ? 1 : 0) + "\n";
  }
  for (int i = 0; i < 10; ++i) {
    text += "s1,2," + std::to_string(i < 9 ? 1 : 0) + "\n";
  }
  text += "s1,,1\ns1,2,NA\n";
  TempDir dir;
  const std::string file = dir.write("p.csv", text);
  const auto result =
      runDepthcue({"analyze", file, "--fit", "psychometric", "--level", "level", "--correct",
                   "correct", "--function", "logistic", "--format", "json"});
  REQUIRE(result.exitCode == 0);
  const std::string& j = result.out;
  CHECK(jsonNumber(j, "mu") == Approx(1.0).epsilon(1e-7));
  CHECK(jsonNumber(j, "sigma") == Approx(1.0 / std::log(4.0)).epsilon(1e-7));
  CHECK(jsonNumber(j, "threshold") == Approx(1.0).epsilon(1e-7));
  CHECK(jsonNumber(j, "deviance") == Approx(0.0).margin(1e-9));
  const double loglik = 3 * std::log(0.75) + std::log(0.25) + 9 * std::log(0.9) + std::log(0.1);
  CHECK(jsonNumber(j, "loglik") == Approx(loglik).epsilon(1e-10));
  CHECK(jsonNumber(j, "n") == 14);
  CHECK(jsonNumber(j, "excluded_missing") == 2);
  CHECK(jsonRaw(j, "group") == "\"all\"");
  CHECK(jsonRaw(j, "converged") == "true");
  CHECK_THAT(j, Catch::Contains("\"ci\": {\"mu\": null, \"sigma\": null, \"threshold\": null}"));
}

TEST_CASE("psychometric fits per --by group with a seeded bootstrap are reproducible") {
  std::string text = "subject,level,correct\n";
  const int correctAt[2][4] = {{6, 7, 9, 10}, {5, 6, 8, 10}};
  for (int s = 0; s < 2; ++s) {
    for (int level = 0; level < 4; ++level) {
      for (int i = 0; i < 10; ++i) {
        text += fmt::format("s{},{},{}\n", s + 1, level + 1, i < correctAt[s][level] ? 1 : 0);
      }
    }
  }
  TempDir dir;
  const std::string file = dir.write("p.csv", text);
  const std::vector<std::string> args = {"analyze", file,      "--fit",       "psychometric",
                                         "--level", "level",   "--correct",   "correct",
                                         "--by",    "subject", "--bootstrap", "50",
                                         "--seed",  "7",       "--format",    "json"};
  const auto first = runDepthcue(args);
  const auto second = runDepthcue(args);
  REQUIRE(first.exitCode == 0);
  CHECK(first.out == second.out);
  CHECK(jsonRaw(first.out, "group") == "\"s1\"");
  CHECK(jsonRaw(first.out, "group", first.out.find("\"s1\"") + 1) == "\"s2\"");
  // The bootstrap interval of mu holds the fitted mu.
  const std::string ciKey = "\"ci\": {\"mu\": [";
  const std::size_t ci = first.out.find(ciKey);
  REQUIRE(ci != std::string::npos);
  double muLow = 0.0, muHigh = 0.0;
  const char* at = first.out.data() + ci + ciKey.size();
  at = std::from_chars(at, first.out.data() + first.out.size(), muLow).ptr + 2;
  std::from_chars(at, first.out.data() + first.out.size(), muHigh);
  CHECK(muLow < jsonNumber(first.out, "mu"));
  CHECK(jsonNumber(first.out, "mu") < muHigh);
  const auto text2 = runDepthcue({"analyze", file, "--fit", "psychometric", "--level", "level",
                                  "--correct", "correct", "--by", "subject"});
  REQUIRE(text2.exitCode == 0);
  CHECK_THAT(text2.out, Catch::Contains("threshold"));
  CHECK_THAT(text2.out, Catch::Contains("\ns1 "));
}

// ---- error messages --------------------------------------------------------------------------

namespace {

std::string errorOf(const std::vector<std::string>& args) {
  const auto result = runDepthcue(args);
  CHECK(result.exitCode == 2);
  CHECK(lineCount(result.err) == 1);
  CHECK(result.out.empty());
  return result.err;
}

} // namespace

TEST_CASE("analyze without --dv, --factor or a file names what is missing") {
  CHECK(errorOf({"analyze", exampleFile, "--factor", "display"}) ==
        "depthcue analyze: missing --dv COLUMN (the dependent variable)\n");
  CHECK(errorOf({"analyze", exampleFile, "--dv", "percent_correct"}) ==
        "depthcue analyze: missing --factor COLUMN (the column whose values form the groups)\n");
  CHECK(errorOf({"analyze", "--dv", "percent_correct", "--factor", "display"}) ==
        "depthcue analyze: missing result FILE (one or more CSV files)\n");
}

TEST_CASE("an unknown column is reported with the file and the known columns") {
  CHECK(errorOf({"analyze", exampleFile, "--dv", "rt", "--factor", "display"}) ==
        "depthcue analyze: unknown column 'rt' in " + exampleFile +
            " (columns: subject, display, method, percent_correct)\n");
  CHECK(errorOf({"analyze", exampleFile, "--dv", "percent_correct", "--factor", "display",
                 "--where", "screen=lf"}) ==
        "depthcue analyze: unknown column 'screen' in " + exampleFile +
            " (columns: subject, display, method, percent_correct)\n");
}

TEST_CASE("a non-numeric value is reported with file, line and column") {
  TempDir dir;
  const std::string file = dir.write("bad.csv", "g,v\na,1\na,2\nb,three\nb,4\n");
  CHECK(errorOf({"analyze", file, "--dv", "v", "--factor", "g"}) ==
        file + ":4: column 'v': 'three' is not a number\n");
}

TEST_CASE("bad option values are usage errors naming the option") {
  CHECK(errorOf({"analyze", exampleFile, "--dv", "percent_correct", "--factor", "display", "--test",
                 "tukey"}) ==
        "depthcue analyze: --test 'tukey': expected anova, welch, levene, brown-forsythe or "
        "all\n");
  CHECK(errorOf({"analyze", exampleFile, "--dv", "percent_correct", "--factor", "display",
                 "--format", "xml"}) ==
        "depthcue analyze: --format 'xml': expected text, json, csv or markdown\n");
  CHECK(errorOf({"analyze", exampleFile, "--dv", "percent_correct", "--factor", "display",
                 "--where", "display"}) ==
        "depthcue analyze: --where 'display': expected COLUMN=VALUE\n");
  CHECK(errorOf({"analyze", exampleFile, "--dv", "percent_correct", "--factor", "display",
                 "--frobnicate"}) ==
        "depthcue analyze: unknown option '--frobnicate' (see 'depthcue analyze --help')\n");
}

TEST_CASE("headers that disagree name the file that differs and how") {
  TempDir dir;
  const std::string a = dir.write("a.csv", "g,v\na,1\nb,2\n");
  const std::string b = dir.write("b.csv", "g,value\na,1\nb,2\n");
  CHECK(errorOf({"analyze", a, b, "--dv", "v", "--factor", "g"}) ==
        b + ":1: header differs from " + a + ": missing column 'v', extra column 'value'\n");
}

TEST_CASE("malformed and unreadable files are reported with file and line") {
  TempDir dir;
  const std::string bad = dir.write("bad.csv", "g,v\na,1\nb,\"2\n");
  CHECK(errorOf({"analyze", bad, "--dv", "v", "--factor", "g"}) ==
        bad + ":3: field 2 ('v'): quoted field is not closed before the end of the file\n");
  const std::string missing = (std::filesystem::temp_directory_path() / "no-such-dc.csv").string();
  CHECK(errorOf({"analyze", missing, "--dv", "v", "--factor", "g"}) ==
        missing + ": cannot open: No such file or directory\n");
  const std::string empty = dir.write("empty.csv", "");
  CHECK(errorOf({"analyze", empty, "--dv", "v", "--factor", "g"}) ==
        empty + ":1: empty file: expected a header row\n");
}

TEST_CASE("data that admit no ANOVA are reported plainly") {
  TempDir dir;
  const std::string one = dir.write("one.csv", "g,v\na,1\na,2\n");
  CHECK(errorOf({"analyze", one, "--dv", "v", "--factor", "g"}) ==
        "depthcue analyze: factor 'g' has 1 level ('a') in the selected rows; a one-way ANOVA "
        "needs at least two\n");
  const std::string gone = dir.write("gone.csv", "g,v\na,1\na,2\nb,\nb,NA\n");
  CHECK(errorOf({"analyze", gone, "--dv", "v", "--factor", "g"}) ==
        "depthcue analyze: g 'b' has no value of 'v' left after excluding 2 missing\n");
  CHECK(errorOf({"analyze", one, "--dv", "v", "--factor", "g", "--where", "g=z"}) ==
        "depthcue analyze: no rows match --where g=z\n");
  const std::string header = dir.write("header.csv", "g,v\n");
  CHECK(errorOf({"analyze", header, "--dv", "v", "--factor", "g"}) == header + ": no data rows\n");
}

TEST_CASE("psychometric fit errors name the option or the row") {
  TempDir dir;
  const std::string file = dir.write("p.csv", "level,correct\n1,1\n2,0\n3,2\n");
  const std::vector<std::string> base = {"analyze", file, "--fit", "psychometric"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = base;
    args.insert(args.end(), extra.begin(), extra.end());
    return errorOf(args);
  };
  CHECK(with({"--correct", "correct"}) ==
        "depthcue analyze: missing --level COLUMN (the stimulus level of each trial)\n");
  CHECK(with({"--level", "level"}) ==
        "depthcue analyze: missing --correct COLUMN (1 for a correct answer, 0 otherwise)\n");
  CHECK(with({"--level", "level", "--correct", "correct"}) ==
        file + ":4: column 'correct': '2' is not 0 or 1\n");
  CHECK(with({"--level", "level", "--correct", "correct", "--function", "probit"}) ==
        "depthcue analyze: --function 'probit': expected gauss, logistic or weibull\n");
  CHECK(with({"--level", "level", "--correct", "correct", "--lapse", "1.5"}) ==
        "depthcue analyze: --lapse 1.5: expected a rate in [0, 1) or 'free'\n");
  CHECK(with({"--level", "level", "--correct", "correct", "--guess", "x"}) ==
        "depthcue analyze: --guess: 'x' is not a number\n");
  CHECK(with({"--level", "level", "--correct", "correct", "--bootstrap", "1"}) ==
        "depthcue analyze: --bootstrap 1: expected 0 (none) or at least 2 samples\n");
  CHECK(with({"--level", "level", "--correct", "correct", "--threshold", "1"}) ==
        "depthcue analyze: --threshold 1: expected a proportion correct in (0, 1)\n");
  CHECK(errorOf({"analyze", file, "--fit", "linear", "--level", "level", "--correct", "correct"}) ==
        "depthcue analyze: --fit 'linear': expected psychometric\n");
}

TEST_CASE("analyze messages about a file place start with it, all others with the command") {
  TempDir dir;
  // A cell with a line break is escaped, so the message stays one line.
  const std::string file = dir.write("q.csv", "g,v\na,1\na,\"1\n2\"\nb,3\nb,4\n");
  CHECK(errorOf({"analyze", file, "--dv", "v", "--factor", "g"}) ==
        file + ":3: column 'v': '1\\n2' is not a number\n");
  const std::string trials = dir.write("t.csv", "level,correct\n1,1\n2,\"0\n1\"\n");
  CHECK(errorOf({"analyze", trials, "--fit", "psychometric", "--level", "level", "--correct",
                 "correct"}) == trials + ":3: column 'correct': '0\\n1' is not a number\n");
  // An analysis that admits no answer is not about a place in a file.
  const std::string flat = dir.write("flat.csv", "g,v\na,1\na,1\nb,1\nb,1\n");
  CHECK(errorOf({"analyze", flat, "--dv", "v", "--factor", "g"}) ==
        "depthcue analyze: one-way ANOVA: all 4 values are identical, so F = 0/0 is undefined\n");
  const std::string huge =
      dir.write("huge.csv", "g,v\na,1e308\na,-1e308\nb,1e308\nb,-1e308\nb,1e308\n");
  CHECK(errorOf({"analyze", huge, "--dv", "v", "--factor", "g"}) ==
        "depthcue analyze: one-way ANOVA: the sums of squares overflow the range of double "
        "(values too large or too far apart, e.g. near +-1e308); rescale the data\n");
}

TEST_CASE("command-line text with a line break is escaped, so the message stays one line") {
  CHECK(errorOf({"analyze", exampleFile, "--dv", "percent_correct", "--factor", "display", "--test",
                 "a\nb"}) ==
        "depthcue analyze: --test 'a\\nb': expected anova, welch, levene, brown-forsythe or all\n");
  CHECK(errorOf({"analyze", exampleFile, "--dv", "percent_correct", "--factor", "display",
                 "--where", "x\r\n"}) ==
        "depthcue analyze: --where 'x\\r\\n': expected COLUMN=VALUE\n");
  CHECK(errorOf({"analyze", exampleFile, "--dv", "percent_correct", "--factor", "display",
                 "--bad\nopt"}) ==
        "depthcue analyze: unknown option '--bad\\nopt' (see 'depthcue analyze --help')\n");
}

TEST_CASE("analyze --fit psychometric --total fits counts like the trials they stand for") {
  TempDir dir;
  // The same data as counts (level, correct, total; two rows for level 2) and as trials.
  const std::string counts =
      dir.write("c.csv", "level,k,n\n1,6,10\n2,3,5\n2,4,7\n3,8,10\n4,11,12\n5,9,10\n");
  std::string trialText = "level,correct\n";
  const int rows[][3] = {{1, 6, 10}, {2, 7, 12}, {3, 8, 10}, {4, 11, 12}, {5, 9, 10}};
  for (const auto& r : rows) {
    for (int t = 0; t < r[2]; ++t) {
      trialText += fmt::format("{},{}\n", r[0], t < r[1] ? 1 : 0);
    }
  }
  const std::string trials = dir.write("t.csv", trialText);
  const auto a = runDepthcue({"analyze", counts, "--fit", "psychometric", "--level", "level",
                              "--correct", "k", "--total", "n", "--format", "json"});
  const auto b = runDepthcue({"analyze", trials, "--fit", "psychometric", "--level", "level",
                              "--correct", "correct", "--format", "json"});
  REQUIRE(a.exitCode == 0);
  REQUIRE(b.exitCode == 0);
  CHECK(jsonRaw(a.out, "total") == "\"n\"");
  CHECK(jsonRaw(b.out, "total") == "null");
  CHECK(jsonNumber(a.out, "n", a.out.find("\"fits\"")) == 54.0);
  CHECK(jsonNumber(a.out, "mu") == jsonNumber(b.out, "mu"));
  CHECK(jsonNumber(a.out, "sigma") == jsonNumber(b.out, "sigma"));
  CHECK(jsonNumber(a.out, "loglik") == jsonNumber(b.out, "loglik"));
}

TEST_CASE("analyze --total rejects counts that are not whole or exceed the trials") {
  TempDir dir;
  auto fit = [&](const std::string& text) {
    const std::string file = dir.write("c.csv", text);
    return errorOf({"analyze", file, "--fit", "psychometric", "--level", "level", "--correct", "k",
                    "--total", "n"});
  };
  const std::string path = (dir.path() / "c.csv").string();
  CHECK(fit("level,k,n\n1,2.5,10\n") ==
        path + ":2: column 'k': '2.5' is not a whole number of correct trials\n");
  CHECK(fit("level,k,n\n1,-1,10\n") ==
        path + ":2: column 'k': '-1' is not a whole number of correct trials\n");
  CHECK(fit("level,k,n\n1,2,0\n") ==
        path + ":2: column 'n': '0' is not a whole number of trials >= 1\n");
  CHECK(fit("level,k,n\n1,2,3.5\n") ==
        path + ":2: column 'n': '3.5' is not a whole number of trials >= 1\n");
  CHECK(fit("level,k,n\n1,7,5\n") ==
        path + ":2: column 'k': 7 correct trials exceed the 5 trials in column 'n'\n");
  CHECK(fit("level,k,m\n1,7,5\n") ==
        "depthcue analyze: unknown column 'n' in " + path + " (columns: level, k, m)\n");
}

TEST_CASE("analyze --lapse-max bounds a free lapse and needs --lapse free") {
  TempDir dir;
  // 20 % errors at the top levels: a free lapse goes as high as its bound allows.
  const std::string file =
      dir.write("l.csv", "level,k,n\n1,52,100\n2,60,100\n3,70,100\n4,78,100\n5,80,100\n6,80,100\n");
  const std::vector<std::string> base = {"analyze", file,    "--fit",     "psychometric",
                                         "--level", "level", "--correct", "k",
                                         "--total", "n",     "--format",  "json"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = base;
    args.insert(args.end(), extra.begin(), extra.end());
    return runDepthcue(args);
  };
  const auto bounded = with({"--lapse", "free", "--lapse-max", "0.05"});
  REQUIRE(bounded.exitCode == 0);
  CHECK(jsonNumber(bounded.out, "lapse_max") == 0.05);
  CHECK(jsonNumber(bounded.out, "lapse", bounded.out.find("\"fits\"")) == 0.05);
  const auto wide = with({"--lapse", "free", "--lapse-max", "0.3"});
  REQUIRE(wide.exitCode == 0);
  const double lapse = jsonNumber(wide.out, "lapse", wide.out.find("\"fits\""));
  CHECK(lapse > 0.15);
  CHECK(lapse < 0.25);
  CHECK(jsonRaw(with({}).out, "lapse_max") == "null");
  auto errorWith = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = base;
    args.insert(args.end(), extra.begin(), extra.end());
    return errorOf(args);
  };
  CHECK(errorWith({"--lapse-max", "0.05"}) ==
        "depthcue analyze: --lapse-max 0.05: only with --lapse free (it bounds the free lapse)\n");
  CHECK(errorWith({"--lapse", "0.02", "--lapse-max", "0.05"}) ==
        "depthcue analyze: --lapse-max 0.05: only with --lapse free (it bounds the free lapse)\n");
  CHECK(errorWith({"--lapse", "free", "--lapse-max", "1"}) ==
        "depthcue analyze: --lapse-max 1: expected a rate in (0, 1)\n");
  CHECK(errorWith({"--lapse", "free", "--lapse-max", "x"}) ==
        "depthcue analyze: --lapse-max: 'x' is not a number\n");
}

TEST_CASE("a group whose free asymptotes exclude the threshold reports NA and the others fit") {
  TempDir dir;
  // Group a rises from chance; group b is flat at 90 % correct, so a free guess settles at
  // 0.8 or above and psi never equals 0.75.
  const std::string file = dir.write("g.csv", "s,level,k,n\n"
                                              "a,1,52,100\na,2,60,100\na,3,78,100\na,4,93,100\n"
                                              "b,1,90,100\nb,2,90,100\nb,3,90,100\nb,4,90,100\n");
  const std::vector<std::string> base = {
      "analyze", file,      "--fit", "psychometric", "--level", "level",   "--correct",
      "k",       "--total", "n",     "--by",         "s",       "--guess", "free"};
  auto json = base;
  json.insert(json.end(), {"--format", "json"});
  const auto j = runDepthcue(json);
  REQUIRE(j.exitCode == 0);
  const std::size_t a = j.out.find("{\"group\": \"a\"");
  const std::size_t b = j.out.find("{\"group\": \"b\"");
  REQUIRE(a != std::string::npos);
  REQUIRE(b != std::string::npos);
  CHECK(jsonRaw(j.out, "threshold", a) != "null");
  CHECK(jsonNumber(j.out, "threshold", a) > 1.0);
  CHECK(jsonRaw(j.out, "threshold", b) == "null");
  CHECK(jsonRaw(j.out, "slope", b) == "null");
  CHECK_THAT(j.out.substr(b), Catch::Contains("no threshold: the fitted psi spans ("));
  const auto text = runDepthcue(base);
  REQUIRE(text.exitCode == 0);
  const std::size_t line = text.out.find("\nb ");
  REQUIRE(line != std::string::npos);
  const std::string row = text.out.substr(line + 1, text.out.find('\n', line + 1) - line - 1);
  CHECK_THAT(row, Catch::Matches(R"(b .* NA +NA .*)")); // threshold and slope
  CHECK_THAT(text.out, Catch::Contains("\nb: "));
  CHECK_THAT(text.out, Catch::Contains("no threshold: the fitted psi spans ("));
}
