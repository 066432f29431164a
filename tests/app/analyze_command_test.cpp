#include "depthcue/renderer/image.hpp"
#include "file_bytes.hpp"
#include "run_command.hpp"
#include "temp_files.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <iterator>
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

} // namespace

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

// ---- error messages --------------------------------------------------------------------------

namespace {

std::string errorOf(const std::vector<std::string>& args) {
  const auto result = runDepthcue(args);
  CHECK(result.exitCode == 2);
  CHECK(lineCount(result.err) == 1);
  CHECK(result.out.empty());
  return result.err;
}

// The error of `analyze FILE --dv v --factor g EXTRA...`, the one-way analysis most error
// cases below run.
std::string oneWayErrorOf(const std::string& file, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args = {"analyze", file, "--dv", "v", "--factor", "g"};
  args.insert(args.end(), extra.begin(), extra.end());
  return errorOf(args);
}

// The error of `analyze EXAMPLE --dv percent_correct --factor display EXTRA...`.
std::string exampleErrorOf(const std::vector<std::string>& extra) {
  std::vector<std::string> args = {"analyze",         exampleFile, "--dv",
                                   "percent_correct", "--factor",  "display"};
  args.insert(args.end(), extra.begin(), extra.end());
  return errorOf(args);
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
  CHECK(exampleErrorOf({"--where", "screen=lf"}) ==
        "depthcue analyze: unknown column 'screen' in " + exampleFile +
            " (columns: subject, display, method, percent_correct)\n");
}

TEST_CASE("a non-numeric value is reported with file, line and column") {
  TempDir dir;
  const std::string file = dir.write("bad.csv", "g,v\na,1\na,2\nb,three\nb,4\n");
  CHECK(oneWayErrorOf(file) == file + ":4: column 'v': 'three' is not a number\n");
  const std::string range = dir.write("range.csv", "g,v\na,1\na,2\nb,1e-400\nb,4\n");
  CHECK(oneWayErrorOf(range) == range + ":4: column 'v': '1e-400' is out of double range (nonzero "
                                        "magnitudes from 4.9e-324 to 1.8e308)\n");
}

TEST_CASE("files with CR line endings and numbers with blanks around them are read") {
  TempDir dir;
  // The same data three ways: LF, CR only (old Mac), and with blanks around the numbers.
  const std::string lf = dir.write("lf.csv", "g,v\na,1\na,2\nb,3\nb,5\n");
  const std::string cr = dir.write("cr.csv", "g,v\ra,1\ra,2\rb,3\rb,5\r");
  const std::string blanks = dir.write("blank.csv", "g,v\na, 1\na,2 \nb,\t3\nb, 5 \n");
  const auto reference = runDepthcue({"analyze", lf, "--dv", "v", "--factor", "g"});
  REQUIRE(reference.exitCode == 0);
  for (const std::string& file : {cr, blanks}) {
    const auto result = runDepthcue({"analyze", file, "--dv", "v", "--factor", "g"});
    INFO(file << ": " << result.err);
    REQUIRE(result.exitCode == 0);
    CHECK(result.out.substr(result.out.find('\n')) ==
          reference.out.substr(reference.out.find('\n')));
  }
}

TEST_CASE("bad option values are usage errors naming the option") {
  CHECK(exampleErrorOf({"--test", "tukey"}) ==
        "depthcue analyze: --test 'tukey': expected anova, welch, levene, brown-forsythe or "
        "all\n");
  CHECK(exampleErrorOf({"--format", "xml"}) ==
        "depthcue analyze: --format 'xml': expected text, json, csv or markdown\n");
  CHECK(exampleErrorOf({"--where", "display"}) ==
        "depthcue analyze: --where 'display': expected COLUMN=VALUE\n");
  CHECK(exampleErrorOf({"--frobnicate"}) ==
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
  CHECK(oneWayErrorOf(bad) ==
        bad + ":3: field 2 ('v'): quoted field is not closed before the end of the file\n");
  const std::string missing = (std::filesystem::temp_directory_path() / "no-such-dc.csv").string();
  CHECK(oneWayErrorOf(missing) == missing + ": cannot open: No such file or directory\n");
  const std::string empty = dir.write("empty.csv", "");
  CHECK(oneWayErrorOf(empty) == empty + ":1: empty file: expected a header row\n");
}

TEST_CASE("data that admit no ANOVA are reported plainly") {
  TempDir dir;
  const std::string one = dir.write("one.csv", "g,v\na,1\na,2\n");
  CHECK(oneWayErrorOf(one) ==
        "depthcue analyze: factor 'g' has 1 level ('a') in the selected rows; a one-way ANOVA "
        "needs at least two\n");
  const std::string gone = dir.write("gone.csv", "g,v\na,1\na,2\nb,\nb,NA\n");
  CHECK(oneWayErrorOf(gone) ==
        "depthcue analyze: g 'b' has no value of 'v' left after excluding 2 missing\n");
  CHECK(oneWayErrorOf(one, {"--where", "g=z"}) == "depthcue analyze: no rows match --where g=z\n");
  const std::string header = dir.write("header.csv", "g,v\n");
  CHECK(oneWayErrorOf(header) == header + ": no data rows\n");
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
  CHECK(oneWayErrorOf(file) == file + ":3: column 'v': '1\\n2' is not a number\n");
  const std::string trials = dir.write("t.csv", "level,correct\n1,1\n2,\"0\n1\"\n");
  CHECK(errorOf({"analyze", trials, "--fit", "psychometric", "--level", "level", "--correct",
                 "correct"}) == trials + ":3: column 'correct': '0\\n1' is not a number\n");
  // An analysis that admits no answer is not about a place in a file.
  const std::string flat = dir.write("flat.csv", "g,v\na,1\na,1\nb,1\nb,1\n");
  CHECK(oneWayErrorOf(flat) ==
        "depthcue analyze: one-way ANOVA: all 4 values are identical, so F = 0/0 is undefined\n");
  const std::string huge =
      dir.write("huge.csv", "g,v\na,1e308\na,-1e308\nb,1e308\nb,-1e308\nb,1e308\n");
  CHECK(oneWayErrorOf(huge) ==
        "depthcue analyze: one-way ANOVA: the sums of squares overflow the range of double "
        "(values too large or too far apart, e.g. near +-1e308); rescale the data\n");
}

TEST_CASE("command-line text with a line break is escaped, so the message stays one line") {
  CHECK(exampleErrorOf({"--test", "a\nb"}) ==
        "depthcue analyze: --test 'a\\nb': expected anova, welch, levene, brown-forsythe or all\n");
  CHECK(exampleErrorOf({"--where", "x\r\n"}) ==
        "depthcue analyze: --where 'x\\r\\n': expected COLUMN=VALUE\n");
  CHECK(exampleErrorOf({"--bad\nopt"}) ==
        "depthcue analyze: unknown option '--bad\\nopt' (see 'depthcue analyze --help')\n");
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

namespace {

// Two subjects' trial rows over five levels: correct more often at larger levels, fixed so
// the fits are the same on every run.
std::string psychometricRows() {
  std::string csv = "subject,level,correct\n";
  const int levels[] = {5, 10, 20, 40, 80};
  for (const std::string subject : {"s1", "s2"}) {
    for (int li = 0; li < 5; ++li) {
      for (int t = 0; t < 10; ++t) {
        const bool correct = t < 4 + li + (subject == "s2" ? 1 : 0);
        csv += fmt::format("{},{},{}\n", subject, levels[li], correct ? 1 : 0);
      }
    }
  }
  return csv;
}

} // namespace

// The report logic is tested in tests/reports; these run the command to hold each flag to the
// option it sets.
TEST_CASE("analyze's formats and tests reach the report: csv, markdown, json with Welch") {
  const auto analyze = [](std::vector<std::string> extra) {
    std::vector<std::string> args = {"analyze",         exampleFile, "--dv",
                                     "percent_correct", "--factor",  "display"};
    args.insert(args.end(), extra.begin(), extra.end());
    return depthcue::test::runDepthcueOk(args).out;
  };
  const std::string csv = analyze({"--format", "csv"});
  CHECK_THAT(csv, Catch::StartsWith("section,"));
  CHECK_THAT(csv, Catch::Contains("light_field"));
  const std::string markdown = analyze({"--format", "markdown"});
  CHECK_THAT(markdown, Catch::Contains("| display |"));
  CHECK_THAT(markdown, Catch::Contains("| light_field |"));
  const std::string welch = analyze({"--test", "welch", "--format", "json"});
  CHECK_THAT(welch, Catch::Contains("\"welch\": {\"f\": "));
  CHECK_THAT(welch, Catch::Contains("\"levene\": null"));
  CHECK_THAT(analyze({"--format", "json"}), Catch::Contains("\"welch\": null"));
}

TEST_CASE("analyze --fit's options reach the fit: --by, --function, --guess free, --bootstrap") {
  TempDir dir("analyze-fit-options");
  const std::string file = dir.write("trials.csv", psychometricRows());
  const std::vector<std::string> args = {
      "analyze", file,   "--fit",    "psychometric", "--level",  "level",       "--correct",
      "correct", "--by", "subject",  "--function",   "logistic", "--bootstrap", "20",
      "--seed",  "7",    "--format", "json"};
  const auto first = depthcue::test::runDepthcueOk(args);
  CHECK(first.out == depthcue::test::runDepthcueOk(args).out); // same seed, same bytes
  CHECK_THAT(first.out, Catch::Contains("\"function\": \"logistic\""));
  CHECK_THAT(first.out, Catch::Contains("\"by\": \"subject\""));
  CHECK_THAT(first.out, Catch::Contains("\"bootstrap\": 20"));
  CHECK_THAT(first.out, Catch::Contains("\"seed\": 7"));
  CHECK_THAT(first.out, Catch::Contains("\"group\": \"s1\""));
  CHECK_THAT(first.out, Catch::Contains("\"group\": \"s2\""));
  CHECK_THAT(first.out, Catch::Contains("\"ci\": {\"mu\": ["));
  const auto freeGuess = depthcue::test::runDepthcueOk({"analyze", file, "--fit", "psychometric",
                                                        "--level", "level", "--correct", "correct",
                                                        "--guess", "free", "--format", "json"});
  CHECK_THAT(freeGuess.out, Catch::Contains("\"guess_free\": true"));
  CHECK_THAT(first.out, Catch::Contains("\"guess_free\": false"));
}

namespace {

// Student's sleep data (R's `sleep`): extra hours of sleep of 10 patients under two drugs.
std::string writeSleep(TempDir& dir) {
  const std::vector<double> a = {0.7, -1.6, -0.2, -1.2, -0.1, 3.4, 3.7, 0.8, 0.0, 2.0};
  const std::vector<double> b = {1.9, 0.8, 1.1, 0.1, -0.1, 4.4, 5.5, 1.6, 4.6, 3.4};
  std::string text = "extra,group,ID\n";
  for (std::size_t i = 0; i < a.size(); ++i) {
    text += fmt::format("{},1,{}\n", a[i], i + 1);
  }
  for (std::size_t i = 0; i < b.size(); ++i) {
    text += fmt::format("{},2,{}\n", b[i], i + 1);
  }
  return dir.write("sleep.csv", text);
}

} // namespace

TEST_CASE("analyze --t-test gives R's t.test numbers with d, g and an APA line") {
  TempDir dir;
  const std::string sleep = writeSleep(dir);
  // R: t.test(extra ~ group, data = sleep): t = -1.8608, df = 17.776, p-value = 0.07939.
  const auto welch =
      runDepthcue({"analyze", sleep, "--t-test", "welch", "--dv", "extra", "--factor", "group"});
  REQUIRE(welch.exitCode == 0);
  CHECK_THAT(welch.out, Catch::StartsWith("Welch's t-test: extra by group (1 - 2): 20 rows from 1 "
                                          "file\n\nt = -1.86081, df = 17.7765, p = 0.079394\n"));
  CHECK_THAT(welch.out, Catch::Contains("\nt(17.78) = -1.86, p = .079, d = -0.83 [-1.74, 0.10]\n"));
  // R: t.test(extra ~ group, data = sleep, paired = TRUE): t = -4.0621, df = 9, p = 0.002833.
  const auto paired = runDepthcue({"analyze", sleep, "--t-test", "paired", "--dv", "extra",
                                   "--factor", "group", "--subject", "ID", "--format", "json"});
  REQUIRE(paired.exitCode == 0);
  CHECK(jsonNumber(paired.out, "t") == Approx(-4.0621).margin(5e-5));
  CHECK(jsonNumber(paired.out, "p") == Approx(0.002833).margin(5e-7));
  CHECK_THAT(paired.out, Catch::Contains("\"apa\": \"t(9) = -4.06, p = .003, d = -1.28 [-2.12, "
                                         "-0.41]\""));
  const auto one = runDepthcue({"analyze", sleep, "--t-test", "one-sample", "--dv", "extra",
                                "--where", "group=1", "--format", "csv"});
  REQUIRE(one.exitCode == 0);
  CHECK_THAT(one.out, Catch::StartsWith("test,n1,n2,t,df,p,"));
  CHECK_THAT(one.out, Catch::Contains("\none-sample,10,0,1.32571"));
}

TEST_CASE("analyze --t-test paired averages a subject's trials per level and says so") {
  TempDir dir;
  // Two trials per subject and level; the cell means are those of the sleep-like pairs
  // (1, 2), (2, 4), (3, 3.5).
  const std::string file =
      dir.write("trials.csv", "s,c,v\na,x,0\na,x,2\na,y,1\na,y,3\nb,x,1\nb,x,3\nb,y,4\nb,y,4\n"
                              "c,x,3\nc,x,3\nc,y,3\nc,y,4\n");
  const auto r = runDepthcue(
      {"analyze", file, "--t-test", "paired", "--dv", "v", "--factor", "c", "--subject", "s"});
  REQUIRE(r.exitCode == 0);
  CHECK_THAT(r.out, Catch::Contains("(12 rows averaged to one value per subject and level: 3 "
                                    "subjects)\n"));
  // Differences -1, -2, -0.5: mean -7/6.
  CHECK_THAT(r.out, Catch::Matches(R"([\s\S]*\nmean difference +-1.16667 [\s\S]*)"));
}

TEST_CASE("analyze --t-test names what is missing or does not fit") {
  TempDir dir;
  const std::string sleep = writeSleep(dir);
  CHECK(errorOf({"analyze", sleep, "--t-test", "z", "--dv", "extra"}) ==
        "depthcue analyze: --t-test 'z': expected one-sample, paired, student or welch\n");
  CHECK(errorOf({"analyze", sleep, "--t-test", "welch", "--factor", "group"}) ==
        "depthcue analyze: missing --dv COLUMN (the values to test)\n");
  CHECK(errorOf({"analyze", sleep, "--t-test", "welch", "--dv", "extra"}) ==
        "depthcue analyze: --t-test welch needs --factor COLUMN (its two levels are compared)\n");
  CHECK(errorOf({"analyze", sleep, "--t-test", "paired", "--dv", "extra", "--factor", "group"}) ==
        "depthcue analyze: --t-test paired needs --subject COLUMN (whose values pair the "
        "levels)\n");
  CHECK(errorOf({"analyze", sleep, "--t-test", "one-sample", "--dv", "extra", "--factor",
                 "group"}) == "depthcue analyze: --t-test one-sample takes no --factor (it tests "
                              "every kept value against --mu)\n");
  CHECK(errorOf({"analyze", sleep, "--t-test", "welch", "--dv", "extra", "--factor", "ID"}) ==
        "depthcue analyze: --factor 'ID' has 10 levels in the selected rows ('1', '2', '3', '4', "
        "'5'); a t-test compares exactly two (--where can keep two)\n");
  const std::string unpaired =
      dir.write("unpaired.csv", "s,c,v\na,x,1\na,y,2\nb,x,3\nc,x,1\nc,y,5\n");
  CHECK(errorOf({"analyze", unpaired, "--t-test", "paired", "--dv", "v", "--factor", "c",
                 "--subject", "s"}) ==
        "depthcue analyze: --subject 's': subject 'b' has no value of 'v' at 'c' 'y'; a paired "
        "test needs every subject at every level (--where can leave the subject out)\n");
}

TEST_CASE("analyze --rank-test gives R's wilcox.test, kruskal.test and friedman.test") {
  TempDir dir;
  const std::string sleep = writeSleep(dir);
  // R: wilcox.test(extra ~ group, data = sleep): W = 25.5, p-value = 0.06933 (ties: normal).
  const auto sum = runDepthcue(
      {"analyze", sleep, "--rank-test", "rank-sum", "--dv", "extra", "--factor", "group"});
  REQUIRE(sum.exitCode == 0);
  CHECK_THAT(sum.out, Catch::StartsWith("Wilcoxon rank-sum test (Mann-Whitney): extra by group "
                                        "(1, 2): 20 rows from 1 file\n\nW = 25.5, p = 0.069328 "
                                        "(normal approximation with continuity correction: ties "
                                        "or zero differences rule out the exact p)\n"));
  // R: wilcox.test(a, b, paired = TRUE): V = 0, p-value = 0.009091.
  const auto signedRank =
      runDepthcue({"analyze", sleep, "--rank-test", "signed-rank", "--dv", "extra", "--factor",
                   "group", "--subject", "ID", "--format", "json"});
  REQUIRE(signedRank.exitCode == 0);
  CHECK(jsonNumber(signedRank.out, "p") == Approx(0.0090906980159250559).epsilon(1e-12));
  CHECK(jsonNumber(signedRank.out, "n") == 9); // one zero difference dropped
  // R: friedman.test(extra ~ group | ID, data = sleep): chi-squared = 9, df = 1, p = 0.0027
  // (= P(|Z| > 3) = 0.0026997960632602).
  const auto f = runDepthcue({"analyze", sleep, "--rank-test", "friedman", "--dv", "extra",
                              "--factor", "group", "--subject", "ID", "--format", "csv"});
  REQUIRE(f.exitCode == 0);
  CHECK_THAT(f.out, Catch::StartsWith("test,n,statistic_name,statistic,df,p,exact,ties\n"
                                      "friedman,10,chi-squared,9,1,0.00269979606326"));
  CHECK(errorOf({"analyze", sleep, "--rank-test", "sign", "--dv", "extra", "--factor", "group"}) ==
        "depthcue analyze: --rank-test 'sign': expected rank-sum, "
        "signed-rank, kruskal-wallis or friedman\n");
  CHECK(errorOf({"analyze", sleep, "--rank-test", "friedman", "--dv", "extra", "--factor",
                 "group"}) == "depthcue analyze: --rank-test friedman needs --subject COLUMN "
                              "(whose values pair the levels)\n");
  CHECK(errorOf({"analyze", sleep, "--rank-test", "kruskal-wallis", "--dv", "extra", "--factor",
                 "group", "--where", "group=1"}) ==
        "depthcue analyze: --factor 'group' has 1 level in the selected rows ('1'); the "
        "Kruskal-Wallis test compares at least two\n");
}

TEST_CASE("analyze --within runs the repeated-measures ANOVA with R's sphericity corrections") {
  TempDir dir;
  // Six subjects at three levels; R (tests/analysis/data/rm_anova.R): F = 12.534, G-G
  // epsilon 0.63838 (p 0.0089852), H-F epsilon 0.76016 (p 0.0052845), Mauchly W 0.43353.
  const std::vector<std::vector<int>> y = {{45, 50, 55}, {42, 42, 45}, {36, 41, 43},
                                           {39, 35, 40}, {51, 55, 59}, {44, 49, 56}};
  std::string text = "subject,cond,v\n";
  for (std::size_t s = 0; s < y.size(); ++s) {
    for (std::size_t c = 0; c < 3; ++c) {
      // Two trials per cell, v ± 1, so the cell means are y and the averaging is said.
      text += fmt::format("s{},c{},{}\ns{},c{},{}\n", s + 1, c + 1, y[s][c] - 1, s + 1, c + 1,
                          y[s][c] + 1);
    }
  }
  const std::string file = dir.write("rm.csv", text);
  const auto r =
      runDepthcue({"analyze", file, "--dv", "v", "--within", "cond", "--subject", "subject"});
  REQUIRE(r.exitCode == 0);
  CHECK_THAT(r.out, Catch::StartsWith("Repeated-measures ANOVA: v ~ cond within subject: 6 "
                                      "subjects at 3 levels, 36 rows from 1 file\n(36 rows "
                                      "averaged to one value per subject and level)\n"));
  CHECK_THAT(r.out, Catch::Contains("\nGreenhouse-Geisser epsilon 0.63838: p = 0.0089852\n"
                                    "Huynh-Feldt epsilon 0.760165: p = 0.0052845\n"));
  CHECK_THAT(r.out, Catch::Contains("\nF(2, 10) = 12.53, p = .002, generalized eta^2 = .17\n"));
  const auto json = runDepthcue({"analyze", file, "--dv", "v", "--within", "cond", "--subject",
                                 "subject", "--format", "json"});
  REQUIRE(json.exitCode == 0);
  CHECK(jsonNumber(json.out, "f") == Approx(12.533980582524261).epsilon(1e-12));
  CHECK(jsonNumber(json.out, "mauchly_w") == Approx(0.43353379206345399).epsilon(1e-11));
  CHECK(errorOf({"analyze", file, "--dv", "v", "--within", "cond"}) ==
        "depthcue analyze: --within needs --subject COLUMN (whose rows are one subject's)\n");
  const std::string gap = dir.write("gap.csv", "subject,cond,v\na,x,1\na,y,2\nb,x,3\n");
  CHECK(errorOf({"analyze", gap, "--dv", "v", "--within", "cond", "--subject", "subject"}) ==
        "depthcue analyze: --subject 'subject': subject 'b' has no value of 'v' at 'cond' 'y'; a "
        "repeated-measures ANOVA needs every subject at every level (--where can leave the "
        "subject out)\n");
}

TEST_CASE("analyze --post-hoc compares every pair after the one-way ANOVA") {
  TempDir dir;
  const std::string sleep = writeSleep(dir);
  // With two groups Tukey's range statistic is sqrt 2 |t|: its p is Student's, R's
  // t.test(extra ~ group, data = sleep, var.equal = TRUE)$p.value = 0.079186714215938.
  const auto tukey = runDepthcue({"analyze", sleep, "--dv", "extra", "--factor", "group",
                                  "--post-hoc", "tukey", "--format", "json"});
  REQUIRE(tukey.exitCode == 0);
  CHECK(jsonNumber(tukey.out, "p_adjusted") == Approx(0.079186714215938).epsilon(1e-11));
  CHECK(jsonNumber(tukey.out, "difference") == Approx(1.58).epsilon(1e-13));
  const auto text = runDepthcue({"analyze", sleep, "--dv", "extra", "--factor", "group",
                                 "--post-hoc", "pooled-t", "--adjust", "bonferroni"});
  REQUIRE(text.exitCode == 0);
  CHECK_THAT(text.out, Catch::Contains("pairwise t-tests with the pooled SD; Bonferroni-adjusted p "
                                       "over 1 pair; 95% intervals per pair, unadjusted\n"));
  CHECK_THAT(text.out, Catch::Contains("\n2 - 1     1.58  0.849091  1.86081  18"));
  CHECK(errorOf({"analyze", sleep, "--dv", "extra", "--factor", "group", "--post-hoc",
                 "scheffe"}) == "depthcue analyze: --post-hoc 'scheffe': expected tukey, "
                                "games-howell, pooled-t or welch-t\n");
  CHECK(errorOf({"analyze", sleep, "--dv", "extra", "--factor", "group", "--post-hoc", "tukey",
                 "--adjust", "holm"}) ==
        "depthcue analyze: --adjust 'holm': only with --post-hoc pooled-t or welch-t (tukey and "
        "games-howell control the family-wise error by the studentized range)\n");
  CHECK(errorOf({"analyze", sleep, "--dv", "extra", "--factor", "group", "--post-hoc", "welch-t",
                 "--adjust", "fdr"}) ==
        "depthcue analyze: --adjust 'fdr': expected holm, bonferroni, bh or none\n");
}

TEST_CASE("analyze --crosstab counts two columns and tests them") {
  TempDir dir;
  const std::string sleep = writeSleep(dir);
  const auto counts = runDepthcue({"analyze", sleep, "--crosstab", "group,ID", "--format", "json"});
  REQUIRE(counts.exitCode == 0);
  // Every subject once in each group: independence holds exactly, X-squared = 0.
  CHECK(jsonNumber(counts.out, "statistic") == 0.0);
  CHECK(errorOf({"analyze", sleep, "--crosstab", "group"}) ==
        "depthcue analyze: --crosstab 'group': expected two columns, ROWS,COLUMNS\n");
  CHECK(errorOf({"analyze", sleep, "--crosstab", "group,"}) ==
        "depthcue analyze: --crosstab 'group,': expected column names separated by commas\n");
  CHECK(errorOf({"analyze", sleep, "--crosstab", "group,nope"}) ==
        "depthcue analyze: unknown column 'nope' in " + sleep + " (columns: extra, group, ID)\n");
}

TEST_CASE("analyze --between with --within runs the mixed ANOVA of the cylinder study") {
  // The bundled rotating-cylinder results: display between subjects, method within. afex
  // 1.2-1, aov_car(percent_correct ~ display + Error(subject / method)): display F =
  // 29.402072986396018, p = 0.00042053703722099708, ges = 0.69743534582110422; method F =
  // 2.0539934448852963, p = 0.18561688557949102; display:method F = 0.56356736242884231.
  const auto json =
      runDepthcue({"analyze", exampleFile, "--dv", "percent_correct", "--between", "display",
                   "--within", "method", "--subject", "subject", "--format", "json"});
  REQUIRE(json.exitCode == 0);
  const std::size_t display = json.out.find("{\"effect\": \"display\"");
  const std::size_t method = json.out.find("{\"effect\": \"method\"");
  const std::size_t both = json.out.find("{\"effect\": \"display:method\"");
  REQUIRE(both != std::string::npos);
  CHECK(jsonNumber(json.out, "f", display) == Approx(29.402072986396018).epsilon(1e-12));
  CHECK(jsonNumber(json.out, "p", display) == Approx(0.00042053703722099708).epsilon(1e-10));
  CHECK(jsonNumber(json.out, "ges", display) == Approx(0.69743534582110422).epsilon(1e-12));
  CHECK(jsonNumber(json.out, "f", method) == Approx(2.0539934448852963).epsilon(1e-12));
  CHECK(jsonNumber(json.out, "p", method) == Approx(0.18561688557949102).epsilon(1e-10));
  CHECK(jsonNumber(json.out, "f", both) == Approx(0.56356736242884231).epsilon(1e-12));
  CHECK(jsonNumber(json.out, "units") == 11);

  const auto text = runDepthcue({"analyze", exampleFile, "--dv", "percent_correct", "--between",
                                 "display", "--within", "method", "--subject", "subject"});
  REQUIRE(text.exitCode == 0);
  CHECK_THAT(text.out, Catch::StartsWith("Mixed ANOVA (Type III sums of squares): percent_correct "
                                         "~ display (2 levels, between) x method (2 levels, "
                                         "within)\n11 subjects (subject), 22 rows from 1 file\n"
                                         "Subjects per between cell (unbalanced): light_field 5, "
                                         "monitor_2d 6\n"));
  CHECK_THAT(text.out, Catch::Contains("\ndisplay: F(1, 9) = 29.40, p < .001, eta^2_p = .77"));

  // Two --within factors alone take the same report (repeated-measures), and refusals.
  CHECK(errorOf({"analyze", exampleFile, "--dv", "percent_correct", "--between", "display",
                 "--within", "method"}) ==
        "depthcue analyze: --within needs --subject COLUMN (whose rows are one subject's)\n");
  CHECK(errorOf({"analyze", exampleFile, "--dv", "percent_correct", "--between", "display",
                 "--ss-type", "1"}) ==
        "depthcue analyze: --ss-type '1': expected 2 or 3 (Type II or III sums of squares)\n");
  CHECK(errorOf({"analyze", exampleFile, "--dv", "percent_correct", "--between", "display,"}) ==
        "depthcue analyze: --between 'display,': expected column names separated by commas\n");
  CHECK(errorOf({"analyze", exampleFile, "--dv", "percent_correct", "--between", "method",
                 "--subject", "subject"}) ==
        "depthcue analyze: --between 'method': subject 'lf01' has rows at both 'xray' and 'mip'; "
        "a between-subject factor is constant within a subject (is it a --within factor?)\n");
}

TEST_CASE("analyze --within A,B runs the two-way repeated-measures ANOVA") {
  TempDir dir;
  // Four subjects, a 2 x 2 within design; afex 1.2-1 on these rows, aov_car(y ~ 1 +
  // Error(s / (a * b))): a F = 68.104477611940297 (p = 0.0037257525789276651, ges =
  // 0.63243243243243241), b and a:b F = 2.882352941176471 (p = 0.1881204043741872).
  std::string csv = "s,a,b,y\n";
  const double y[4][4] = {{1, 2, 4, 3}, {2, 2.5, 5, 6}, {0.5, 1, 3, 2.5}, {1.5, 3, 4.5, 5}};
  for (int s = 0; s < 4; ++s) {
    for (int c = 0; c < 4; ++c) {
      csv += fmt::format("s{},a{},b{},{}\n", s, c / 2, c % 2, y[s][c]);
    }
  }
  const std::string file = dir.write("two.csv", csv);
  const auto r = runDepthcue(
      {"analyze", file, "--dv", "y", "--within", "a,b", "--subject", "s", "--format", "csv"});
  REQUIRE(r.exitCode == 0);
  CHECK_THAT(r.out, Catch::StartsWith("section,effect,df1,df2,sum_sq,error_ss,f,p,ges,pes,"));
  CHECK_THAT(r.out, Catch::Contains("\neffect,a,1,3,"));
  CHECK_THAT(r.out, Catch::Contains("\neffect,a:b,1,3,"));
  const auto json = runDepthcue(
      {"analyze", file, "--dv", "y", "--within", "a,b", "--subject", "s", "--format", "json"});
  REQUIRE(json.exitCode == 0);
  const std::size_t a = json.out.find("{\"effect\": \"a\"");
  const std::size_t ab = json.out.find("{\"effect\": \"a:b\"");
  REQUIRE(ab != std::string::npos);
  CHECK(jsonNumber(json.out, "f", a) == Approx(68.104477611940297).epsilon(1e-12));
  CHECK(jsonNumber(json.out, "p", a) == Approx(0.0037257525789276651).epsilon(1e-10));
  CHECK(jsonNumber(json.out, "ges", a) == Approx(0.63243243243243241).epsilon(1e-12));
  CHECK(jsonNumber(json.out, "f", ab) == Approx(2.882352941176471).epsilon(1e-12));
  CHECK(jsonNumber(json.out, "p", ab) == Approx(0.1881204043741872).epsilon(1e-10));
  const auto text =
      runDepthcue({"analyze", file, "--dv", "y", "--within", "a,b", "--subject", "s"});
  CHECK_THAT(text.out, Catch::StartsWith("Repeated-measures ANOVA (Type III sums of squares): y ~ "
                                         "a (2 levels, within) x b (2 levels, within)\n4 "
                                         "subjects (s), 16 rows from 1 file\n\n"));
}

TEST_CASE("the README's worked example prints what the binary prints") {
  std::ifstream in(std::string(DEPTHCUE_SOURCE_DIR) + "/README.md");
  const std::string readme((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t section = readme.find("## Worked example: the rotating cylinder");
  REQUIRE(section != std::string::npos);
  const std::string open = "```text\n";
  const std::size_t begin = readme.find(open, section);
  REQUIRE(begin != std::string::npos);
  const std::size_t end = readme.find("```", begin + open.size());
  const std::string shown = readme.substr(begin + open.size(), end - begin - open.size());
  const auto r = runDepthcue({"analyze", exampleFile, "--dv", "percent_correct", "--between",
                              "display", "--within", "method", "--subject", "subject"});
  REQUIRE(r.exitCode == 0);
  CHECK(r.out == shown);
}

TEST_CASE("analyze --glmm fits the trial-level model and refuses bad options by name") {
  const std::string counts =
      std::string(DEPTHCUE_SOURCE_DIR) + "/tests/reports/data/glmm_two_factor.csv";
  // glmer on the same trials (tests/reports/data/glmm_two_factor_r.txt): log L =
  // -1644.7809086255636, the a:b likelihood-ratio chi^2 = 10.144170594557636.
  const auto json =
      runDepthcue({"analyze", counts, "--glmm", "--correct", "correct", "--total", "total",
                   "--fixed", "a,b", "--subject", "subject", "--format", "json"});
  REQUIRE(json.exitCode == 0);
  CHECK(jsonNumber(json.out, "loglik") == Approx(-1644.7809086255636).epsilon(1e-9));
  CHECK(jsonNumber(json.out, "chi_squared", json.out.find("\"term\": \"a:b\", \"df\"")) ==
        Approx(10.144170594557636).epsilon(1e-6));
  CHECK(jsonNumber(json.out, "quadrature_points") == 10);
  const std::vector<std::string> base = {"analyze", counts,  "--glmm",  "--correct", "correct",
                                         "--total", "total", "--fixed", "a,b"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = base;
    args.insert(args.end(), extra.begin(), extra.end());
    return errorOf(args);
  };
  CHECK(with({}) == "depthcue analyze: --glmm needs --subject COLUMN (whose trials share a "
                    "random effect)\n");
  CHECK(with({"--subject", "subject", "--link", "cloglog"}) ==
        "depthcue analyze: --link 'cloglog': expected logit or probit\n");
  CHECK(with({"--subject", "subject", "--nagq", "30"}) ==
        "depthcue analyze: --nagq '30': expected a whole number of quadrature points from 1 "
        "(Laplace) to 25\n");
  CHECK(with({"--subject", "subject", "--random-slopes", "--nagq", "5"}) ==
        "depthcue analyze: --nagq above 1 needs a single random effect; --random-slopes takes "
        "the Laplace approximation (--nagq 1), as lme4\n");
  CHECK(errorOf({"analyze", counts, "--glmm", "--correct", "correct", "--subject", "subject"}) ==
        counts + ":2: column 'correct': '12' is not 0 or 1\n");
}

TEST_CASE("bench analyze runs the within-subject model cases on a small file") {
  // Small and without the R peer: the benchmark's path, not its timing, is under test.
  const auto rm = runDepthcue({"bench", "analyze", "--case", "rm-anova", "--rows", "400",
                               "--subjects", "10", "--repeats", "1", "--no-peer"});
  REQUIRE(rm.exitCode == 0);
  CHECK_THAT(rm.out, Catch::Contains("file: 400 trials of 10 subjects\n"));
  CHECK_THAT(rm.out, Catch::Contains("display x method RM ANOVA: median "));
  CHECK_THAT(rm.out, Catch::Contains("peer: not run (--no-peer)\n"));
  const auto glmm = runDepthcue({"bench", "analyze", "--case", "glmm", "--rows", "400",
                                 "--subjects", "10", "--repeats", "1", "--no-peer"});
  REQUIRE(glmm.exitCode == 0);
  CHECK_THAT(glmm.out, Catch::Contains("10-point AGQ: median "));
  const auto bad = runDepthcue({"bench", "analyze", "--case", "anova2"});
  CHECK(bad.exitCode == 2);
  CHECK(bad.err == "depthcue bench: --case anova2: expected oneway, rm-anova or glmm\n");
}

TEST_CASE("analyze --ss-type with one --within factor takes the factorial report") {
  const auto r = runDepthcue({"analyze", exampleFile, "--dv", "percent_correct", "--within",
                              "method", "--subject", "subject", "--ss-type", "2"});
  REQUIRE(r.exitCode == 0);
  CHECK_THAT(r.out, Catch::StartsWith("Repeated-measures ANOVA (Type II sums of squares): "
                                      "percent_correct ~ method (2 levels, within)\n"));
}

TEST_CASE("analyze --emmeans and --adjust are checked by name") {
  const std::vector<std::string> base = {"analyze",   exampleFile, "--dv",     "percent_correct",
                                         "--between", "display",   "--within", "method",
                                         "--subject", "subject"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = base;
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  };
  CHECK(errorOf(with({"--adjust", "holm"})) ==
        "depthcue analyze: --adjust 'holm': only with --emmeans FACTOR (the pairs it adjusts)\n");
  CHECK(errorOf(with({"--emmeans", "display", "--adjust", "sidak"})) ==
        "depthcue analyze: --adjust 'sidak': expected tukey, holm, bonferroni, bh or none\n");
  const auto r = runDepthcue(with({"--emmeans", "display"}));
  REQUIRE(r.exitCode == 0);
  // Two levels: Tukey's p is the t test's.
  CHECK_THAT(r.out, Catch::Contains("\nlight_field - monitor_2d "));
}

namespace {

// Pixels of `image` within 12 of the colour "#rrggbb" in every channel.
std::size_t pixelsNear(const depthcue::renderer::Image8& image, unsigned rgb) {
  const int want[3] = {static_cast<int>((rgb >> 16) & 0xff), static_cast<int>((rgb >> 8) & 0xff),
                       static_cast<int>(rgb & 0xff)};
  std::size_t count = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      bool near = true;
      for (int c = 0; c < 3; ++c) {
        near = near && std::abs(static_cast<int>(image.at(x, y, c)) - want[c]) <= 12;
      }
      count += near ? 1 : 0;
    }
  }
  return count;
}

} // namespace

TEST_CASE("analyze --plot draws the condition means and each subject's line", "[needs-gui]") {
  TempDir dir;
  const std::string plots = (dir.path() / "plots").string();
  const auto r =
      runDepthcue({"analyze", exampleFile, "--dv", "percent_correct", "--between", "display",
                   "--within", "method", "--subject", "subject", "--plot", plots});
  REQUIRE(r.exitCode == 0);
  CHECK_THAT(r.err, Catch::Contains("wrote " + plots + "/condition_means.png\n"));
  CHECK_THAT(r.out, Catch::StartsWith("Mixed ANOVA"));
  const std::string svg = depthcue::test::readBytes(plots + "/condition_means.svg");
  CHECK_THAT(svg, Catch::Contains("percent_correct: mean by method and display (95% CI of the "
                                  "subjects' values)"));
  CHECK_THAT(svg, Catch::Contains("display light_field"));
  CHECK_THAT(svg, Catch::Contains("each subject"));
  CHECK_THAT(svg, Catch::Contains(">xray<"));
  const auto png = depthcue::renderer::readPng(plots + "/condition_means.png");
  CHECK(png.width == 900);
  // The two displays' mean lines (2.5 px wide, dark) and their subjects' light lines.
  CHECK(pixelsNear(png, 0x1f4e99) > 500);
  CHECK(pixelsNear(png, 0xc62828) > 500);
  CHECK(pixelsNear(png, 0xebaaaa) > 200);
}

TEST_CASE("analyze --fit psychometric --plot draws the data, the fits and the thresholds",
          "[needs-gui]") {
  TempDir dir;
  std::string csv = "display,level,correct,total\n";
  const int correct[2][5] = {{6, 12, 25, 36, 40}, {3, 6, 14, 27, 37}};
  const int levels[5] = {10, 20, 30, 40, 60};
  const int totals[5] = {20, 40, 40, 40, 60}; // the dots' sizes differ
  for (int g = 0; g < 2; ++g) {
    for (int i = 0; i < 5; ++i) {
      csv += fmt::format("d{},{},{},{}\n", g, levels[i], correct[g][i], totals[i]);
    }
  }
  const std::string file = dir.write("counts.csv", csv);
  const std::string plots = (dir.path() / "fits").string();
  const auto r = runDepthcue({"analyze", file, "--fit", "psychometric", "--level", "level",
                              "--correct", "correct", "--total", "total", "--by", "display",
                              "--guess", "0", "--plot", plots});
  REQUIRE(r.exitCode == 0);
  const std::string svg = depthcue::test::readBytes(plots + "/psychometric_curves.svg");
  CHECK_THAT(svg, Catch::Contains("d0: fit"));
  CHECK_THAT(svg, Catch::Contains("d1: threshold "));
  CHECK_THAT(svg, Catch::Contains("proportion correct"));
  const auto png = depthcue::renderer::readPng(plots + "/psychometric_curves.png");
  CHECK(pixelsNear(png, 0x1f4e99) > 500);
  CHECK(pixelsNear(png, 0xc62828) > 500);
}
