// analyze --between / --within's report: trial rows averaged to one value per subject and
// cell, then the factorial ANOVA; against afex on the same data (tests/analysis/data/
// factorial_anova.R), and every refusal's message.
#include "depthcue/core/error.hpp"
#include "depthcue/reports/factorial_anova.hpp"
#include "depthcue/results/csv_reader.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace depthcue;
using reports::FactorialReport;
using reports::FactorialRequest;
using reports::Format;

namespace {

const std::filesystem::path kFixture =
    std::filesystem::path(DEPTHCUE_SOURCE_DIR) / "tests/analysis/data/factorial_anova_r.txt";

// obk.long as trial rows: each fixture value v becomes two trials v ± 0.25 (so the report
// must average them), subjects listed from the last, cells from the last hour, and one
// trial with a missing value.
std::string obkTrials() {
  std::ifstream in(kFixture);
  std::vector<std::string> units;
  bool inObk = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("dataset ", 0) == 0) {
      inObk = line.rfind("dataset obk ", 0) == 0;
    } else if (inObk && line.rfind("unit ", 0) == 0) {
      units.push_back(line.substr(5));
    }
  }
  REQUIRE(units.size() == 16);
  std::string csv = "id,treatment,gender,phase,hour,value\n";
  for (std::size_t u = units.size(); u-- > 0;) {
    std::istringstream fields(units[u]);
    int treatment = 0, gender = 0;
    fields >> treatment >> gender;
    std::vector<double> v(15);
    for (double& x : v) {
      fields >> x;
    }
    for (std::size_t c = v.size(); c-- > 0;) {
      for (const double d : {-0.25, 0.25}) {
        csv +=
            fmt::format("s{},t{},g{},p{},h{},{}\n", u, treatment, gender, c / 5, c % 5, v[c] + d);
      }
    }
  }
  csv += "s0,t0,g0,p0,h0,NA\n";
  return csv;
}

// effect name -> F, from the fixture's obk lines of this type.
std::map<std::string, double> obkF(int type) {
  std::ifstream in(kFixture);
  std::map<std::string, double> out;
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string kind, label, name;
    int t = 0;
    double df1 = 0, df2 = 0, ss = 0, sse = 0, f = 0;
    fields >> kind >> label >> t >> name >> df1 >> df2 >> ss >> sse >> f;
    if (kind == "effect" && label == "obk" && t == type) {
      out[name] = f;
    }
  }
  return out;
}

FactorialReport reportOf(const std::string& csv, FactorialRequest request) {
  return reports::factorialReport(results::parseCsv(csv, "t.csv"), request, {});
}

std::string errorOf(const std::string& csv, const FactorialRequest& request) {
  try {
    reportOf(csv, request);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

} // namespace

TEST_CASE("the mixed ANOVA report averages trials per subject and cell, as afex") {
  const std::string csv = obkTrials();
  for (const int type : {2, 3}) {
    FactorialRequest request{"value",
                             {"treatment", "gender"},
                             {"phase", "hour"},
                             "id",
                             type == 2 ? analysis::SumOfSquaresType::II
                                       : analysis::SumOfSquaresType::III,
                             {},
                             analysis::EmmAdjust::Tukey};
    const FactorialReport r = reportOf(csv, request);
    CHECK(r.anova.units == 16);
    CHECK(r.rowsUsed == 480);
    CHECK(r.aggregated);
    CHECK(r.excludedMissing == 1);
    const auto reference = obkF(type);
    REQUIRE(r.anova.effects.size() == reference.size());
    for (const auto& e : r.anova.effects) {
      const std::string name = analysis::effectName(e, r.design);
      INFO(name << " type " << type);
      CHECK(e.f == Approx(reference.at(name)).epsilon(1e-11));
    }
  }
  const FactorialRequest request{
      "value", {"treatment", "gender"},   {"phase", "hour"}, "id", analysis::SumOfSquaresType::III,
      {},      analysis::EmmAdjust::Tukey};
  const FactorialReport r = reportOf(csv, request);
  const std::string text = reports::render(r, Format::Text);
  CHECK_THAT(text, Catch::StartsWith(
                       "Mixed ANOVA (Type III sums of squares): value ~ treatment (3 levels, "
                       "between) x gender (2 levels, between) x phase (3 levels, within) x hour "
                       "(5 levels, within)\n16 subjects (id), 481 rows from 1 file\n480 rows "
                       "averaged to one value per subject and within cell\n"));
  // afex: phase F(1.60, 15.99) = 16.13 with the Greenhouse-Geisser correction.
  CHECK_THAT(text, Catch::Contains("\nphase: F(1.60, 15.99) = 16.13, p < .001, eta^2_p = .62"));
  CHECK_THAT(text, Catch::Contains("(Greenhouse-Geisser)\n"));
  CHECK_THAT(text, Catch::Contains("\nSphericity (within terms of more than one contrast"));
  CHECK_THAT(text, Catch::Contains("Subjects per between cell (unbalanced): "));
  const std::string json = reports::render(r, Format::Json);
  CHECK_THAT(json, Catch::Contains("\"ss_type\": \"III\""));
  CHECK_THAT(json, Catch::Contains("{\"effect\": \"treatment:gender:phase:hour\", \"between\": "
                                   "[\"treatment\", \"gender\"], \"within\": [\"phase\", "
                                   "\"hour\"], \"df1\": 16, \"df2\": 80"));
  const std::string csvOut = reports::render(r, Format::Csv);
  CHECK(std::count(csvOut.begin(), csvOut.end(), '\n') == 16); // header + 15 effects
  CHECK_THAT(csvOut, Catch::StartsWith("section,effect,df1,df2,sum_sq,error_ss,f,p,ges,pes,"));
  CHECK_THAT(reports::render(r, Format::Markdown), Catch::Contains("| Effect | Df |"));
}

TEST_CASE("a between-subjects factorial report takes each row as an observation") {
  std::string csv = "a,b,y\n";
  const double y[2][2][3] = {{{1, 2, 4}, {3, 5, 4}}, {{6, 5, 7}, {9, 8, 11}}};
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      for (int k = 0; k < (i == 1 && j == 1 ? 3 : 2); ++k) {
        csv += fmt::format("a{},b{},{}\n", i, j, y[i][j][k]);
      }
    }
  }
  const FactorialReport r = reportOf(csv, {"y",
                                           {"a", "b"},
                                           {},
                                           std::nullopt,
                                           analysis::SumOfSquaresType::II,
                                           {},
                                           analysis::EmmAdjust::Tukey});
  CHECK(r.anova.units == 9);
  CHECK_FALSE(r.aggregated);
  const std::string text = reports::render(r, Format::Text);
  CHECK_THAT(text, Catch::StartsWith("Between-subjects ANOVA (Type II sums of squares): y ~ a (2 "
                                     "levels, between) x b (2 levels, between)\n9 observations, 9 "
                                     "rows from 1 file\nObservations per between cell "
                                     "(unbalanced): a0:b0 2, a0:b1 2, a1:b0 2, a1:b1 3\n"));
  CHECK_THAT(text, Catch::Contains("partial omega^2"));
  REQUIRE(r.anova.effects.size() == 3);
  // The interaction of a 2 x 2 design is one contrast, the same in Type II and III.
  const FactorialReport three = reportOf(csv, {"y",
                                               {"a", "b"},
                                               {},
                                               std::nullopt,
                                               analysis::SumOfSquaresType::III,
                                               {},
                                               analysis::EmmAdjust::Tukey});
  CHECK(three.anova.effects[2].ss == Approx(r.anova.effects[2].ss).epsilon(1e-13));
  CHECK(three.anova.effects[0].ss != Approx(r.anova.effects[0].ss).epsilon(1e-6));
}

TEST_CASE("the factorial report names the subject, factor and cell it cannot use") {
  const analysis::SumOfSquaresType III = analysis::SumOfSquaresType::III;
  const std::string base = "s,g,w,y\na,g1,w1,1\na,g1,w2,2\nb,g2,w1,3\nb,g2,w2,5\nc,g1,w1,2\n"
                           "c,g1,w2,2.5\nd,g2,w1,4\nd,g2,w2,4.5\n";
  CHECK(errorOf(base + "e,g1,w1,3\n",
                {"y", {"g"}, {"w"}, "s", III, {}, analysis::EmmAdjust::Tukey}) ==
        "--subject 's': subject 'e' has no value of 'y' at 'w' 'w2'; a mixed ANOVA needs every "
        "subject in every within cell (--where can leave the subject out)");
  CHECK(errorOf(base + "a,g2,w1,3\n",
                {"y", {"g"}, {"w"}, "s", III, {}, analysis::EmmAdjust::Tukey}) ==
        "--between 'g': subject 'a' has rows at both 'g1' and 'g2'; a between-subject factor is "
        "constant within a subject (is it a --within factor?)");
  CHECK(errorOf(base, {"y", {"g"}, {"g"}, "s", III, {}, analysis::EmmAdjust::Tukey}) ==
        "--within 'g': the column is already used as the dependent variable, the subject or "
        "another factor");
  CHECK(errorOf("s,g,w,y\na,g1,w1,1\na,g1,w2,2\n",
                {"y", {}, {"w", "g"}, "s", III, {}, analysis::EmmAdjust::Tukey}) ==
        "--within 'g' has 1 level in the selected rows ('g1'); a factor needs at least two");
  const std::string crossed = "a,b,y\nx,u,1\nx,u,2\nx,v,3\nx,v,3.5\ny,u,4\ny,u,6\n";
  CHECK(
      errorOf(crossed, {"y", {"a", "b"}, {}, std::nullopt, III, {}, analysis::EmmAdjust::Tukey}) ==
      "the between cell 'a' 'y', 'b' 'v' has no rows in the selected rows; a between-subjects "
      "ANOVA needs every combination of the --between levels");
  CHECK_THAT(errorOf(base, {"y", {"g"}, {"nope"}, "s", III, {}, analysis::EmmAdjust::Tukey}),
             Catch::Contains("'nope'"));
}

TEST_CASE("the factorial report adds a factor's estimated marginal means and its pairs") {
  const std::string csv = obkTrials();
  FactorialRequest request{
      "value", {"treatment", "gender"},   {"phase", "hour"}, "id", analysis::SumOfSquaresType::III,
      {},      analysis::EmmAdjust::Tukey};
  request.emmeans = "phase";
  request.adjust = analysis::EmmAdjust::Holm;
  const FactorialReport r = reportOf(csv, request);
  REQUIRE(r.means);
  CHECK(r.means->within);
  // emmeans (tests/analysis/data/factorial_means_r.txt): phase p0, p1, p2 are its fup, post,
  // pre, here in order of first appearance p2, p1, p0; Holm's fup - pre p is
  // 0.00026655816094111001, here the pair "p2 - p0".
  const std::string text = reports::render(r, Format::Text);
  CHECK_THAT(text, Catch::Contains("\nEstimated marginal means of phase (between cells weighted "
                                   "equally; SE from the residual covariance"));
  CHECK_THAT(text, Catch::Contains("\nPairwise comparisons (first - second; p adjusted: holm):"));
  const std::string json = reports::render(r, Format::Json);
  const std::size_t at = json.find("\"contrast\": \"p2 - p0\"");
  REQUIRE(at != std::string::npos);
  const std::size_t key = json.find("\"p_adjusted\": ", at);
  CHECK(std::stod(json.substr(key + 14)) == Approx(0.00026655816094111001).epsilon(1e-12));
  // The CSV holds the same rows: three emmean and three pair rows after the effects.
  const std::string csvOut = reports::render(r, Format::Csv);
  CHECK(std::count(csvOut.begin(), csvOut.end(), '\n') == 1 + 15 + 3 + 3);
  const std::size_t pair = csvOut.find("\npair,p2 - p0,,10,,,,");
  REQUIRE(pair != std::string::npos);
  const std::string pairRow = csvOut.substr(pair + 1, csvOut.find('\n', pair + 1) - pair - 1);
  CHECK(std::stod(pairRow.substr(pairRow.rfind(',') + 1)) ==
        Approx(0.00026655816094111001).epsilon(1e-12));
  CHECK_THAT(csvOut, Catch::Contains("\nemmean,p0,,10,"));
  request.emmeans = "age";
  CHECK(errorOf(csv, request) == "--emmeans 'age': not a --between or --within factor of the "
                                 "design");
}
