#include "run_command.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <string>

using depthcue::test::lineCount;
using depthcue::test::runDepthcue;

namespace {

// Checks a one-line error with exit code 2.
void checkError(const std::vector<std::string>& args, const std::string& message) {
  const auto result = runDepthcue(args);
  INFO(result.out);
  CHECK(result.exitCode == 2);
  CHECK(result.err == message + "\n");
  CHECK(lineCount(result.err) == 1);
  CHECK(result.out.empty()); // nothing half-printed before the failure
}

// Checks a successful run whose output holds every one of `parts`.
void checkOutput(const std::vector<std::string>& args, const std::vector<std::string>& parts) {
  const auto result = runDepthcue(args);
  INFO(result.err);
  CHECK(result.exitCode == 0);
  for (const std::string& part : parts) {
    CHECK_THAT(result.out, Catch::Contains(part));
  }
}

} // namespace

TEST_CASE("stats f-pvalue prints the seed study's p-values with 17 significant digits") {
  const auto a = runDepthcue({"stats", "f-pvalue", "2.48479", "1", "17"});
  CHECK(a.exitCode == 0);
  CHECK_THAT(a.out, Catch::Matches(R"(0\.1333\d{13}\n)"));
  CHECK(std::stod(a.out) == Approx(0.13338).margin(5e-6));
  const auto b = runDepthcue({"stats", "f-pvalue", "0.0451025", "1", "29"});
  CHECK(std::stod(b.out) == Approx(0.83330).margin(5e-6));
  const auto c = runDepthcue({"stats", "f-pvalue", "1.73418", "1", "29"});
  CHECK(std::stod(c.out) == Approx(0.19819).margin(5e-6));
}

TEST_CASE("stats f-pvalue accepts non-integer degrees of freedom") {
  // F(2, 7.5) tail in closed form: (1 + 2 * 3 / 7.5)^-3.75.
  const auto r = runDepthcue({"stats", "f-pvalue", "3", "2", "7.5"});
  CHECK(r.exitCode == 0);
  CHECK(std::stod(r.out) == Approx(std::pow(1.8, -3.75)).epsilon(1e-15));
}

TEST_CASE("stats f-pvalue reports bad arguments in one line") {
  checkError({"stats", "f-pvalue", "2.5", "1"},
             "depthcue stats: missing DF2 (usage: depthcue stats f-pvalue F DF1 DF2)");
  checkError({"stats", "f-pvalue", "abc", "1", "17"}, "depthcue stats: F: 'abc' is not a number");
  checkError({"stats", "f-pvalue", "-1", "1", "17"},
             "depthcue stats f-pvalue: F distribution: F must be >= 0, got -1");
  checkError({"stats", "f-pvalue", "1", "0", "17"},
             "depthcue stats f-pvalue: F distribution: df1 must be a finite number > 0, got 0");
  checkError({"stats", "f-pvalue", "1", "1", "17", "4"},
             "depthcue stats: unexpected argument '4' (see 'depthcue stats --help')");
}

TEST_CASE("stats power gives the n per group for a wanted power (pwr.anova.test example)") {
  checkOutput({"stats", "power", "--f", "0.25", "--groups", "4", "--power", "0.8"},
              {"effect: Cohen's f = 0.25\n", "design: one-way ANOVA, 4 groups, alpha = 0.05\n",
               "n per group for 80% power: 45 (180 in total; power 0.80"});
}

TEST_CASE("stats power gives the power for an n per group") {
  // R: pwr.anova.test(f = 0.28, k = 4, n = 20, sig.level = 0.05) gives power = 0.5149793.
  checkOutput({"stats", "power", "--f=0.28", "--groups=4", "--n=20"},
              {"design: one-way ANOVA, 4 groups of 20, alpha = 0.05\n", "power: 0.5149793\n"});
}

TEST_CASE("stats power --from-anova answers how many subjects the seed time effect needed") {
  // f = sqrt(2.485 / 17) = 0.382330; partial eta^2 = 2.485 / 19.485 = 0.127534. 28 per group:
  // the smallest n whose power reaches 0.8 (checked against the non-central F series in
  // tests/analysis/power_test.cpp).
  checkOutput({"stats", "power", "--from-anova", "2.485,1,17"},
              {"Cohen's f = 0.38233 (from F(1, 17) = 2.485: partial eta^2 = 0.127534)",
               "design: one-way ANOVA, 2 groups, alpha = 0.05\n",
               "n per group for 80% power: 28 (56 in total; power 0.80"});
}

TEST_CASE("stats power reports bad arguments in one line") {
  checkError({"stats", "power", "--groups", "2", "--n", "10"},
             "depthcue stats: the effect size is required: --f COHEN_F or --from-anova F,DF1,DF2");
  checkError({"stats", "power", "--f", "0.25", "--from-anova", "2,1,17"},
             "depthcue stats: give either --f or --from-anova, not both");
  checkError({"stats", "power", "--f", "0.25", "--groups", "2", "--n", "10", "--power", "0.8"},
             "depthcue stats: give either --n (power for that n) or --power (n for that power), "
             "not both");
  checkError({"stats", "power", "--f", "0.25", "--n", "10"},
             "depthcue stats: --groups K is required");
  checkError({"stats", "power", "--f", "0.25", "--groups", "3"},
             "depthcue stats: give --n N (power for that n) or --power P (n for that power)");
  checkError({"stats", "power", "--from-anova", "2.485,1"},
             "depthcue stats: --from-anova: '2.485,1' is not F,DF1,DF2 (e.g. 2.485,1,17)");
  checkError({"stats", "power", "--from-anova", "2.485,1,17", "--groups", "3"},
             "depthcue stats: --groups 3 does not match --from-anova DF1 = 1 (a one-way ANOVA "
             "of k groups has DF1 = k - 1)");
  checkError({"stats", "power", "--from-anova", "2.485,1.5,17"},
             "depthcue stats: --from-anova: DF1 must be a whole number for a one-way design, "
             "got 1.5");
  checkError({"stats", "power", "--f", "0.25", "--groups", "1", "--n", "10"},
             "depthcue stats power: ANOVA power: needs at least two groups, got 1");
  checkError({"stats", "power", "--f", "0.25", "--groups", "2", "--power", "1"},
             "depthcue stats power: ANOVA sample size: wanted power must be between alpha "
             "(0.05) and 1, got 1");
  checkError({"stats", "power", "--f", "x", "--groups", "2", "--n", "3"},
             "depthcue stats: --f: 'x' is not a number");
  checkError({"stats", "power", "--f", "0.2", "--groups", "2", "--n", "3", "--alpah", "0.1"},
             "depthcue stats: unknown option '--alpah' (see 'depthcue stats --help')");
}

TEST_CASE("stats power of a huge effect is 1, not a Boost error") {
  const auto r = runDepthcue({"stats", "power", "--f", "1e6", "--groups", "2", "--n", "1000"});
  CHECK(r.exitCode == 0);
  CHECK(r.err.empty());
  CHECK_THAT(r.out, Catch::EndsWith("power: 1\n"));
}

TEST_CASE("stats power bounds DF1 and --groups and prints nothing before an error") {
  checkError({"stats", "power", "--from-anova", "2,1e30,17"},
             "depthcue stats: --from-anova: DF1 = 1e+30 is too large: a one-way design of at "
             "most 1000000 groups has DF1 <= 999999");
  checkError({"stats", "power", "--from-anova", "2,1000000,17"},
             "depthcue stats: --from-anova: DF1 = 1e+06 is too large: a one-way design of at "
             "most 1000000 groups has DF1 <= 999999");
  checkError({"stats", "power", "--f", "0.25", "--groups", "9223372036854775807", "--power", "0.8"},
             "depthcue stats: --groups 9223372036854775807 is too many: at most 1000000");
  checkError({"stats", "power", "--f", "0.25", "--groups", "1000001", "--n", "10"},
             "depthcue stats: --groups 1000001 is too many: at most 1000000");
  checkError({"stats", "power", "--from-anova", "+-2,1,17"},
             "depthcue stats: --from-anova: '+-2,1,17' is not F,DF1,DF2 (e.g. 2.485,1,17)");
  checkError({"stats", "power", "--f", "+-0.25", "--groups", "2", "--n", "3"},
             "depthcue stats: --f: '+-0.25' is not a number");
}

TEST_CASE("stats binomial prints p and the Clopper-Pearson interval") {
  // R: binom.test(682, 925, p = 3/4): p-value = 0.3825, 95 % CI 0.7076683 0.7654066.
  checkOutput({"stats", "binomial", "682", "925", "--p0", "0.75"},
              {"binomial test: 682 of 925 (estimate 0.737297) against p0 = "
               "0.75, two-sided\n",
               "p = 0.3824", "95% Clopper-Pearson interval: [0.7076683, 0.7654066]\n"});
}

TEST_CASE("stats --format json holds every number at full precision") {
  const auto binomial =
      runDepthcue({"stats", "binomial", "682", "925", "--p0", "0.75", "--format", "json"});
  REQUIRE(binomial.exitCode == 0);
  CHECK_THAT(binomial.out, Catch::StartsWith("{\n  \"computation\": \"binomial\",\n  \"k\": 682,\n"
                                             "  \"n\": 925,\n  \"p0\": 0.75,\n"));
  CHECK_THAT(binomial.out, Catch::Contains("\n  \"ci\": [0.70766"));
  const auto power = runDepthcue(
      {"stats", "power", "--f", "0.28", "--groups", "4", "--n", "20", "--format", "json"});
  REQUIRE(power.exitCode == 0);
  CHECK_THAT(power.out, Catch::Contains("\n  \"n_total\": 80,\n  \"power\": 0.514979"));
  const auto f = runDepthcue({"stats", "f-pvalue", "4", "1", "17", "--format", "json"});
  REQUIRE(f.exitCode == 0);
  CHECK(f.out == "{\n  \"computation\": \"f-pvalue\",\n  \"f\": 4,\n  \"df1\": 1,\n  "
                 "\"df2\": 17,\n  \"p\": 0.061738606530119172\n}\n");
  checkError({"stats", "f-pvalue", "4", "1", "17", "--format", "csv"},
             "depthcue stats: --format 'csv': expected text or json");
}

TEST_CASE("stats binomial one-sided against chance") {
  // 9 of 10 at 1/2: P(X >= 9) = 11/1024 = 0.0107421875 exactly.
  checkOutput({"stats", "binomial", "9", "10", "--p0", "0.5", "--alternative", "greater"},
              {"p = 0.0107421875\n", ", 1]\n"});
}

TEST_CASE("stats binomial reports bad arguments in one line") {
  checkError({"stats", "binomial", "9", "10"},
             "depthcue stats: --p0 P is required (the chance rate, e.g. 0.5 for two "
             "alternatives)");
  checkError({"stats", "binomial", "11", "10", "--p0", "0.5"},
             "depthcue stats binomial: binomial test: successes (11) cannot exceed trials (10)");
  checkError({"stats", "binomial", "-1", "10", "--p0", "0.5"},
             "depthcue stats: K must be >= 0, got -1");
  checkError({"stats", "binomial", "9.5", "10", "--p0", "0.5"},
             "depthcue stats: K: '9.5' is not a whole number");
  checkError({"stats", "binomial", "9", "10", "--p0", "0.5", "--alternative", "bigger"},
             "depthcue stats: --alternative: 'bigger' is not one of two-sided, greater, less");
  checkError({"stats", "binomial", "9"},
             "depthcue stats: missing N (usage: depthcue stats binomial K N --p0 P)");
}

TEST_CASE("stats without a known computation reports it in one line") {
  checkError({"stats", "anova"}, "depthcue stats: unknown computation 'anova' (known: f-pvalue, "
                                 "power, binomial, crosstab, dprime, dprime-2afc)");
  checkError({"stats"}, "depthcue stats: missing computation (f-pvalue, power, binomial, "
                        "crosstab, dprime or dprime-2afc)");
}

TEST_CASE("stats dprime prints d' and c with their SEs and intervals") {
  // H = 0.8, F = 0.2 without correction: d' = 2 z(0.8) = 1.683242 (Macmillan & Creelman).
  checkOutput({"stats", "dprime", "40", "10", "10", "40", "--correction", "none"},
              {"yes/no: 40 hits, 10 misses, 10 false alarms, 40 correct rejections; correction "
               "none: hit rate 0.8, false-alarm rate 0.2\n",
               "d' = 1.683242 (SE 0.2857531; 95% CI [1.123177, 2.243308])\n", "\nc = "});
  // A perfect hit rate needs the correction, the default.
  checkOutput({"stats", "dprime", "20", "0", "3", "17"},
              {"correction log-linear: hit rate 0.9761905, false-alarm rate 0.1666667\n"});
  checkError({"stats", "dprime", "20", "0", "3", "17", "--correction", "none"},
             "depthcue stats dprime: signal detection: hit rate 1 makes z infinite (so d' is); "
             "the log-linear correction avoids it");
  checkError({"stats", "dprime", "20", "0", "3", "17", "--correction", "hautus"},
             "depthcue stats: --correction 'hautus': expected log-linear or none");
  checkError({"stats", "dprime", "1", "2", "3"},
             "depthcue stats: missing CORRECT_REJECTIONS (usage: depthcue stats dprime HITS "
             "MISSES FALSE_ALARMS CORRECT_REJECTIONS)");
  checkError({"stats", "dprime", "1", "-2", "3", "4"},
             "depthcue stats: MISSES must be >= 0, got -2");
  const auto json = runDepthcue(
      {"stats", "dprime", "40", "10", "10", "40", "--correction", "none", "--format", "json"});
  REQUIRE(json.exitCode == 0);
  CHECK_THAT(json.out, Catch::Contains("\n  \"dprime\": {\"value\": 1.683242467145828"));
}

TEST_CASE("stats dprime-2afc is sqrt(2) z(PC)") {
  checkOutput({"stats", "dprime-2afc", "76", "100", "--correction", "none"},
              {"2AFC: 76 correct of 100; correction none: proportion correct 0.76\n",
               "d' = 0.9988627 (SE 0.1942872; 95% CI [0.6180668, 1.379659])\n"});
  checkError({"stats", "dprime-2afc", "11", "10"},
             "depthcue stats dprime-2afc: signal detection: 11 correct of 10 trials is more than "
             "there were");
}

TEST_CASE("stats crosstab tests counts already tabulated, as analyze --crosstab") {
  // Agresti's tea tasting in R 4.2.2: fisher.test p = 0.48571428571428527, conditional MLE
  // odds ratio 6.408309; chisq.test (Yates) X-squared = 0.5, p = 0.47950012218695337.
  const auto r = runDepthcue({"stats", "crosstab", "3,1/1,3", "--row-names", "milk,tea",
                              "--column-names", "said-milk,said-tea", "--format", "json"});
  REQUIRE(r.exitCode == 0);
  CHECK_THAT(r.out, Catch::Contains("\"row_levels\": [\"milk\", \"tea\"]"));
  CHECK_THAT(r.out, Catch::Contains("\"p\": 0.4857142857142"));
  CHECK_THAT(r.out, Catch::Contains("\"statistic\": 0.5, \"df\": 1, \"p\": 0.479500122186953"));
  const auto text = runDepthcue({"stats", "crosstab", "12,5/4,9", "--no-correction"});
  REQUIRE(text.exitCode == 0);
  CHECK_THAT(text.out, Catch::StartsWith("Counts as given: a 2 x 2 table of 30 counts\n\nrows \\ "
                                         "columns  column1  column2  total\nrow1"));
  CHECK_THAT(text.out, Catch::Contains("\nPearson's chi-squared test: X-squared = "));
  const auto ragged = runDepthcue({"stats", "crosstab", "3,1/1"});
  CHECK(ragged.exitCode == 2);
  CHECK(ragged.err == "depthcue stats crosstab: the table's rows have 2 and 1 counts; every row "
                      "needs one per column\n");
  const auto names = runDepthcue({"stats", "crosstab", "3,1/1,3", "--row-names", "a"});
  CHECK(names.exitCode == 2);
  CHECK(names.err == "depthcue stats crosstab: 1 row and 2 column names for a 2 x 2 table\n");
  const auto bad = runDepthcue({"stats", "crosstab", "3,x/1,2"});
  CHECK(bad.exitCode == 2);
  CHECK(bad.err == "depthcue stats: a count: 'x' is not a whole number\n");
}
