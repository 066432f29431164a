// The psychometric-fit report on data whose answers are known, and its renderers; the
// command's flags and messages are tested in tests/app.

#include "depthcue/reports/psychometric_fits.hpp"
#include "depthcue/results/csv_reader.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

using namespace depthcue;
using reports::FitReport;
using reports::FitRequest;
using reports::Format;

namespace {

FitRequest request(std::string level, std::string correct,
                   std::optional<std::string> total = std::nullopt,
                   std::optional<std::string> by = std::nullopt) {
  FitRequest r;
  r.level = std::move(level);
  r.correct = std::move(correct);
  r.total = std::move(total);
  r.by = std::move(by);
  return r;
}

FitReport fitOf(const std::string& csv, const FitRequest& r) {
  return reports::fitReport(results::parseCsv(csv, "p.csv"), r, {});
}

} // namespace

TEST_CASE("a psychometric fit recovers parameters that the data determine exactly") {
  // Two levels with 2AFC proportions 0.75 and 0.9: a logistic with guess 0.5 passes through
  // both exactly, so the ML fit is psi(1) = 0.75 -> mu = 1 and psi(2) = 0.9 -> F = 0.8 ->
  // (2 - 1) / sigma = ln 4. The deviance is 0 and the threshold at 75 % is mu.
  std::string text = "subject,level,correct\n";
  for (int i = 0; i < 4; ++i) {
    text += fmt::format("s1,1,{}\n", i < 3 ? 1 : 0);
  }
  for (int i = 0; i < 10; ++i) {
    text += fmt::format("s1,2,{}\n", i < 9 ? 1 : 0);
  }
  text += "s1,,1\ns1,2,NA\n";
  FitRequest logistic = request("level", "correct");
  logistic.options.shape = analysis::PsychometricShape::Logistic;
  const FitReport r = fitOf(text, logistic);
  REQUIRE(r.fits.size() == 1);
  const analysis::PsychometricFit& f = r.fits[0].fit;
  CHECK(f.mu == Approx(1.0).epsilon(1e-7));
  CHECK(f.sigma == Approx(1.0 / std::log(4.0)).epsilon(1e-7));
  CHECK(*f.threshold == Approx(1.0).epsilon(1e-7));
  CHECK(f.deviance == Approx(0.0).margin(1e-9));
  const double loglik = 3 * std::log(0.75) + std::log(0.25) + 9 * std::log(0.9) + std::log(0.1);
  CHECK(f.logLikelihood == Approx(loglik).epsilon(1e-10));
  CHECK(f.trials == 14);
  CHECK(r.excludedMissing == 2);
  CHECK(r.fits[0].group == "all");
  CHECK(f.converged);
  CHECK_THAT(reports::render(r, Format::Json),
             Catch::Contains("\"ci\": {\"mu\": null, \"sigma\": null, \"threshold\": null}"));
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
  FitRequest bySubject = request("level", "correct", std::nullopt, "subject");
  bySubject.options.bootstrapSamples = 50;
  bySubject.options.bootstrapSeed = 7;
  const FitReport first = fitOf(text, bySubject);
  const FitReport second = fitOf(text, bySubject);
  CHECK(reports::render(first, Format::Json) == reports::render(second, Format::Json));
  REQUIRE(first.fits.size() == 2);
  CHECK(first.fits[0].group == "s1");
  CHECK(first.fits[1].group == "s2");
  // The bootstrap interval of mu holds the fitted mu.
  const analysis::PsychometricFit& f = first.fits[0].fit;
  REQUIRE(f.muCi);
  CHECK(f.muCi->low < f.mu);
  CHECK(f.mu < f.muCi->high);
  const std::string out = reports::render(first, Format::Text);
  CHECK_THAT(out, Catch::Contains("threshold"));
  CHECK_THAT(out, Catch::Contains("\ns1 "));
  CHECK_THAT(out, Catch::Contains("Parametric bootstrap, 50 samples, seed 7:\n"));
}

TEST_CASE("analyze --fit psychometric --total fits counts like the trials they stand for") {
  // The same data as counts (level, correct, total; two rows for level 2) and as trials.
  const std::string counts = "level,k,n\n1,6,10\n2,3,5\n2,4,7\n3,8,10\n4,11,12\n5,9,10\n";
  std::string trials = "level,correct\n";
  const int rows[][3] = {{1, 6, 10}, {2, 7, 12}, {3, 8, 10}, {4, 11, 12}, {5, 9, 10}};
  for (const auto& r : rows) {
    for (int t = 0; t < r[2]; ++t) {
      trials += fmt::format("{},{}\n", r[0], t < r[1] ? 1 : 0);
    }
  }
  const FitReport a = fitOf(counts, request("level", "k", "n"));
  const FitReport b = fitOf(trials, request("level", "correct"));
  CHECK_THAT(reports::render(a, Format::Json), Catch::Contains("\"total\": \"n\","));
  CHECK_THAT(reports::render(b, Format::Json), Catch::Contains("\"total\": null,"));
  CHECK(a.fits.at(0).fit.trials == 54);
  CHECK(a.fits[0].fit.mu == b.fits.at(0).fit.mu);
  CHECK(a.fits[0].fit.sigma == b.fits[0].fit.sigma);
  CHECK(a.fits[0].fit.logLikelihood == b.fits[0].fit.logLikelihood);
}

TEST_CASE("a group whose free asymptotes exclude the threshold reports NA and the others fit") {
  // Group a rises from chance; group b is flat at 90 % correct, so a free guess settles at
  // 0.8 or above and psi never equals 0.75.
  FitRequest r = request("level", "k", "n", "s");
  r.options.guessFree = true;
  const FitReport report = fitOf("s,level,k,n\n"
                                 "a,1,52,100\na,2,60,100\na,3,78,100\na,4,93,100\n"
                                 "b,1,90,100\nb,2,90,100\nb,3,90,100\nb,4,90,100\n",
                                 r);
  REQUIRE(report.fits.size() == 2);
  const analysis::PsychometricFit& a = report.fits[0].fit;
  const analysis::PsychometricFit& b = report.fits[1].fit;
  REQUIRE(a.threshold);
  CHECK(*a.threshold > 1.0);
  CHECK_FALSE(b.threshold);
  CHECK_FALSE(b.slopeAtThreshold);
  CHECK_THAT(b.note, Catch::Contains("no threshold: the fitted psi spans ("));
  const std::string json = reports::render(report, Format::Json);
  const std::string jsonB = json.substr(json.find("{\"group\": \"b\""));
  CHECK_THAT(jsonB, Catch::Contains("\"threshold\": null, \"slope\": null,"));
  const std::string text = reports::render(report, Format::Text);
  const std::size_t line = text.find("\nb ");
  REQUIRE(line != std::string::npos);
  const std::string row = text.substr(line + 1, text.find('\n', line + 1) - line - 1);
  CHECK_THAT(row, Catch::Matches(R"(b .* NA +NA .*)")); // threshold and slope
  CHECK_THAT(text, Catch::Contains("\nb: "));
  CHECK_THAT(text, Catch::Contains("no threshold: the fitted psi spans ("));
}

TEST_CASE(
    "fits with --compare test equal thresholds and slopes across the --by groups, as R's glm") {
  // The Gauss groups of tests/analysis/data/psychometric_comparison_r.txt as count rows; R's
  // glm (probit, guess and lapse 0): separate log L -252.2611243711535, equal threshold
  // -267.42129140526475, equal slope -261.26592166344744, identical -275.9614600977979.
  std::ifstream in(std::string(DEPTHCUE_SOURCE_DIR) +
                   "/tests/analysis/data/psychometric_comparison_r.txt");
  REQUIRE(in);
  std::string csv = "display,level,correct,total\n";
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string kind, label, group, level, correct, total;
    fields >> kind >> label >> group >> level >> correct >> total;
    if (kind == "group" && label == "gauss") {
      csv += fmt::format("d{},{},{},{}\n", group, level, correct, total);
    }
  }
  FitRequest r = request("level", "correct", "total", "display");
  r.options.guess = 0.0;
  r.compare = true;
  const FitReport report = reports::fitReport(results::parseCsv(csv, "g.csv"), r, {});
  REQUIRE(report.comparison);
  CHECK(report.comparison->logLikSeparate == Approx(-252.2611243711535).epsilon(1e-10));
  CHECK(report.comparison->logLikEqualThreshold == Approx(-267.42129140526475).epsilon(1e-10));
  CHECK(report.comparison->logLikEqualSlope == Approx(-261.26592166344744).epsilon(1e-10));
  CHECK(report.comparison->logLikIdentical == Approx(-275.9614600977979).epsilon(1e-10));
  const std::string text = reports::render(report, Format::Text);
  CHECK_THAT(text, Catch::Contains("\nLikelihood-ratio tests across the display groups (guess 0, "
                                   "lapse 0 fixed):\n"));
  CHECK_THAT(text, Catch::Contains("\nAPA: equal thresholds: chi^2(2) = 30.32, p < .001\n"));
  CHECK_THAT(reports::render(report, Format::Json),
             Catch::Contains("\"comparison\": {\"loglik_separate\": -252.26112437"));
  // The CSV gains the section columns and a row per model.
  const std::string csvOut = reports::render(report, Format::Csv);
  CHECK_THAT(csvOut, Catch::Contains(",deviance_p_bootstrap,section,subject,model,statistic,"
                                     "test_df,test_df2,test_p,estimate\n"));
  CHECK_THAT(csvOut, Catch::Contains(",comparison,,equal_threshold,30.32"));
  CHECK_THAT(csvOut, Catch::Contains(",comparison,,identical,"));
  r.by.reset();
  CHECK_THROWS_WITH(reports::fitReport(results::parseCsv(csv, "g.csv"), r, {}),
                    "--compare tests the --by groups against each other: give --by COLUMN");
}

TEST_CASE("fits with --per-subject test the thresholds within subjects") {
  // Six subjects, two displays, five levels of 40 trials; counts from a Gauss with guess 0.5
  // whose mu is the subject's own plus 6 on the monitor, so each subject's fits converge.
  std::string csv = "subject,display,level,correct,total\n";
  const double offsets[6] = {18, 21, 24, 20, 26, 23};
  const double levels[5] = {5, 15, 25, 35, 50};
  for (int s = 0; s < 6; ++s) {
    for (int d = 0; d < 2; ++d) {
      for (const double x : levels) {
        const double mu = offsets[s] + 6.0 * d + (s % 2 == 0 ? 1.5 : -1.0) * d;
        const double psi = 0.5 + 0.5 * 0.5 * std::erfc(-(x - mu) / (9.0 * std::sqrt(2.0)));
        csv += fmt::format("s{},{},{},{},40\n", s, d == 0 ? "lf" : "mon", x,
                           static_cast<int>(std::lround(40.0 * psi)));
      }
    }
  }
  FitRequest r = request("level", "correct", "total", "display");
  r.perSubject = "subject";
  const FitReport report = reports::fitReport(results::parseCsv(csv, "s.csv"), r, {});
  REQUIRE(report.perSubject);
  const reports::SubjectThresholds& s = *report.perSubject;
  REQUIRE(s.subjects.size() == 6);
  CHECK(s.excluded.empty());
  // Each threshold is the subject's own fit; the test is the paired t of those thresholds.
  std::vector<double> lf, mon;
  for (std::size_t i = 0; i < 6; ++i) {
    for (int d = 0; d < 2; ++d) {
      std::vector<analysis::LevelCount> counts;
      for (const double x : levels) {
        const double mu = offsets[i] + 6.0 * d + (i % 2 == 0 ? 1.5 : -1.0) * d;
        const double psi = 0.5 + 0.5 * 0.5 * std::erfc(-(x - mu) / (9.0 * std::sqrt(2.0)));
        counts.push_back({x, static_cast<std::size_t>(std::lround(40.0 * psi)), 40});
      }
      const double t = *analysis::fitPsychometric(counts, {}).threshold;
      CHECK(s.thresholds[i][static_cast<std::size_t>(d)] == Approx(t).epsilon(1e-9));
      (d == 0 ? lf : mon).push_back(t);
    }
  }
  REQUIRE(s.paired);
  const analysis::TTestResult t = analysis::pairedTTest(lf, mon);
  CHECK(s.paired->t == Approx(t.t).epsilon(1e-9));
  CHECK(s.paired->estimate < -4.0); // the monitor's thresholds are higher
  const std::string text = reports::render(report, Format::Text);
  CHECK_THAT(text, Catch::Contains("\nThresholds per subject (one fit per subject and group, no "
                                   "bootstrap):\n"));
  CHECK_THAT(text, Catch::Contains("\nPaired t-test of the thresholds (lf - mon): mean "
                                   "difference "));
  CHECK_THAT(reports::render(report, Format::Json),
             Catch::Contains("\"per_subject\": {\"column\": \"subject\", \"groups\": [\"lf\", "
                             "\"mon\"]"));
  const std::string csvOut = reports::render(report, Format::Csv);
  CHECK(std::count(csvOut.begin(), csvOut.end(), '\n') == 1 + 2 + 12 + 1);
  CHECK_THAT(csvOut, Catch::Contains(",subject_threshold,s0,,,,,,\n"));
  CHECK_THAT(csvOut, Catch::Contains(",within_subject_test,,paired-t,"));
  r.by.reset();
  CHECK_THROWS_WITH(reports::fitReport(results::parseCsv(csv, "s.csv"), r, {}),
                    "--per-subject compares the --by groups within subjects: give --by COLUMN");
}
