// The one-way report against values worked out by hand and by independent routes, and its
// renderers; the command's flags and messages are tested in tests/app.

#include "depthcue/reports/format.hpp"
#include "depthcue/reports/one_way.hpp"
#include "depthcue/results/csv_reader.hpp"

#include <algorithm>
#include <boost/math/distributions/fisher_f.hpp>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

using namespace depthcue;
using reports::Format;
using reports::OneWayReport;

namespace {

const std::string exampleFile =
    std::string(DEPTHCUE_SOURCE_DIR) + "/examples/results/rotating_cylinder.csv";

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

OneWayReport exampleReport(const reports::TestChoice& choice = {}) {
  return reports::oneWayReport(results::readCsvFile(exampleFile), "percent_correct", "display", {},
                               choice);
}

OneWayReport reportOf(const std::string& csv, const std::string& dv, const std::string& factor,
                      const std::vector<results::RowFilter>& filters = {}) {
  return reports::oneWayReport(results::parseCsv(csv, "t.csv"), dv, factor, filters, {});
}

} // namespace

TEST_CASE("the bundled rotating-cylinder example holds the study's means") {
  CHECK(mean(lightField) == 87.0);
  CHECK(mean(monitor2d) == 56.25);
  const OneWayReport r = exampleReport();
  REQUIRE(r.groups.size() == 2);
  // Groups in order of first appearance.
  CHECK(r.groups[0].name == "light_field");
  CHECK(r.groups[1].name == "monitor_2d");
  CHECK(r.groups[0].n == 10);
  CHECK(r.groups[0].mean == 87.0);
  CHECK(r.groups[1].n == 12);
  CHECK(r.groups[1].mean == 56.25);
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

  const OneWayReport r = exampleReport();
  const analysis::OneWayAnova& a = r.anova;
  CHECK(a.dfBetween == 1);
  CHECK(a.dfWithin == 20);
  CHECK(a.ssBetween == Approx(ssBetween).epsilon(1e-13));
  CHECK(a.ssWithin == Approx(ssWithin).epsilon(1e-13));
  CHECK(a.msBetween == Approx(ssBetween).epsilon(1e-13));
  CHECK(a.msWithin == Approx(ssWithin / 20).epsilon(1e-13));
  CHECK(a.f == Approx(f).epsilon(1e-13));
  CHECK(a.p == Approx(p).epsilon(1e-10));
  CHECK(a.eta2 == Approx(ssBetween / (ssBetween + ssWithin)).epsilon(1e-13));
  CHECK(a.r2 == Approx(ssBetween / (ssBetween + ssWithin)).epsilon(1e-13));
  CHECK(
      a.omega2 ==
      Approx((ssBetween - ssWithin / 20) / (ssBetween + ssWithin + ssWithin / 20)).epsilon(1e-13));
  CHECK(a.residSd == Approx(std::sqrt(ssWithin / 20)).epsilon(1e-13));
  // Descriptives: SD from the hand-computed SS, SEM, and the t-based interval.
  const analysis::GroupDescriptives& lf = r.groups[0];
  CHECK(*lf.sd == Approx(std::sqrt(1510.0 / 9)).epsilon(1e-13));
  CHECK(*lf.sem == Approx(std::sqrt(1510.0 / 9 / 10)).epsilon(1e-13));
  // t(0.975, 9) = 2.2621571627409915 (published tables give 2.262157).
  CHECK(*lf.ciLow == Approx(87 - 2.2621571627409915 * std::sqrt(1510.0 / 90)).epsilon(1e-9));
  CHECK(*lf.ciHigh == Approx(87 + 2.2621571627409915 * std::sqrt(1510.0 / 90)).epsilon(1e-9));
  CHECK(r.excludedMissing == 0);
  CHECK_FALSE(r.welch); // only the ANOVA was asked for
}

TEST_CASE("Welch, Levene and Brown-Forsythe of --test all match independent computations") {
  const OneWayReport r = exampleReport(*reports::testChoiceNamed("all"));
  REQUIRE(r.welch);
  REQUIRE(r.levene);
  REQUIRE(r.brownForsythe);
  // Welch with two groups is the square of Welch's t: F = d^2 / (s1^2/n1 + s2^2/n2), with the
  // Welch-Satterthwaite df.
  const double a = 1510.0 / 9 / 10, b = 906.25 / 11 / 12;
  const double welchF = 30.75 * 30.75 / (a + b);
  const double welchDf2 = (a + b) * (a + b) / (a * a / 9 + b * b / 11);
  CHECK(r.welch->f == Approx(welchF).epsilon(1e-12));
  CHECK(r.welch->df1 == 1);
  CHECK(r.welch->df2 == Approx(welchDf2).epsilon(1e-12));
  CHECK(r.welch->p == Approx(boost::math::cdf(boost::math::complement(
                                 boost::math::fisher_f(1, welchDf2), welchF)))
                          .epsilon(1e-9));
  const double leveneF = twoGroupF(absDeviations(lightField, mean(lightField)),
                                   absDeviations(monitor2d, mean(monitor2d)));
  CHECK(r.levene->f == Approx(leveneF).epsilon(1e-12));
  CHECK(r.levene->df2 == 20);
  const double bfF = twoGroupF(absDeviations(lightField, median(lightField)),
                               absDeviations(monitor2d, median(monitor2d)));
  CHECK(r.brownForsythe->f == Approx(bfF).epsilon(1e-12));
  CHECK(r.brownForsythe->p ==
        Approx(boost::math::cdf(boost::math::complement(boost::math::fisher_f(1, 20), bfF)))
            .epsilon(1e-9));
}

TEST_CASE("missing values are excluded and counted, never read as 0") {
  const OneWayReport r = reportOf("subject,display,rt\n"
                                  "a,lf,10\n"
                                  "b,lf,\n"
                                  "c,lf,14\n"
                                  "d,2d,NA\n"
                                  "e,2d,20\n"
                                  "f,2d,24\n"
                                  "g,,99\n"
                                  "h,2d,22\n",
                                  "rt", "display");
  CHECK(r.excludedMissing == 3); // two empty/NA rt and one empty display
  REQUIRE(r.groups.size() == 2);
  CHECK(r.groups[0].name == "lf");
  CHECK(r.groups[0].n == 2);
  CHECK(r.groups[0].mean == 12);
  CHECK(r.groups[1].name == "2d");
  CHECK(r.groups[1].n == 3);
  CHECK(r.groups[1].mean == 22);
  // SS_within = (4 + 4) + (4 + 4 + 0) = 16 on 3 df; SS_between = 2*3/5 * 100 = 120.
  CHECK(r.anova.ssWithin == Approx(16).epsilon(1e-14));
  CHECK(r.anova.ssBetween == Approx(120).epsilon(1e-14));
  CHECK_THAT(reports::render(r, Format::Text),
             Catch::EndsWith("Excluded for missing values (empty or NA): 3 rows\n"));
}

TEST_CASE("zero within-group variance gives F = inf, written as the JSON string \"inf\"") {
  const OneWayReport r = reportOf("g,v\na,1\na,1\nb,2\nb,2\n", "v", "g");
  CHECK(std::isinf(r.anova.f));
  CHECK(r.anova.p == 0);
  CHECK_THAT(reports::render(r, Format::Json), Catch::Contains("\"f\": \"inf\", \"p\": 0,"));
  CHECK_THAT(reports::render(r, Format::Text), Catch::Contains(" Inf "));
}

TEST_CASE("text output prints group means with the digits that tell them apart") {
  // Means 1e12 + 0.15 and 1e12 + 0.35: at 6 digits both would read 1e+12.
  const OneWayReport offset =
      reportOf("g,v\na,1000000000000.1\na,1000000000000.2\nb,1000000000000.3\nb,1000000000000.4\n",
               "v", "g");
  const std::string text = reports::render(offset, Format::Text);
  CHECK_THAT(text, Catch::Contains("\na  2  1000000000000.1  0.0706934"));
  CHECK_THAT(text, Catch::Contains("\nb  2  1000000000000.4  0.0706934"));
  CHECK(reports::distinguishingDigits(std::vector<double>{1e12 + 0.15, 1e12 + 0.35}) == 14);
  // Ordinary data keep 6; equal values need no more.
  CHECK(reports::distinguishingDigits(std::vector<double>{87.0, 56.25}) == 6);
  CHECK(reports::distinguishingDigits(std::vector<double>{1e12, 1e12}) == 6);
  CHECK(reports::distinguishingDigits(std::vector<double>{1.0, std::nextafter(1.0, 2.0)}) == 17);
}

TEST_CASE("CSV output is one table that the reader's own rules accept") {
  reports::TestChoice welch;
  welch.welch = true;
  const std::string out = reports::render(exampleReport(welch), Format::Csv);
  CHECK_THAT(out, Catch::StartsWith("section,term,n,mean,sd,sem,ci_low,ci_high,df1,df2,sum_sq,"
                                    "mean_sq,f,p,statistic,p_adjusted\ngroup,light_field,10,87,"));
  CHECK_THAT(out, Catch::Contains("\nanova,display,,,,,,,1,20,"));
  CHECK_THAT(out, Catch::Contains("\nanova,Residuals,,,,,,,20,,2416.25,120.8125,,,,\n"));
  CHECK_THAT(out, Catch::Contains("\nwelch,display,"));
  CHECK_THAT(out, Catch::Contains("\neta2_interval,display,,,,,0."));
  CHECK_THAT(out, Catch::EndsWith("\nexcluded_missing,,0,,,,,,,,,,,,,\n"));
  // The output is a well-formed CSV table for depthcue's own reader, numbers at 17 digits.
  const results::Table table = results::parseCsv(out, "out.csv");
  REQUIRE(table.rowCount() == 7);
  CHECK(table.cell(1, 1) == "monitor_2d");
  CHECK(*table.number(1, table.columnIndex("mean")) == 56.25);
  CHECK(*table.number(3, table.columnIndex("sum_sq")) == Approx(2416.25).epsilon(1e-15));
}

TEST_CASE("markdown output holds the same tables") {
  const std::string out = reports::render(exampleReport(), Format::Markdown);
  CHECK_THAT(out, Catch::Contains("| display | n | mean | sd | sem | 95% CI low | 95% CI "
                                  "high |\n| :--- | ---: |"));
  CHECK_THAT(out, Catch::Contains("| Residuals | 20 | 2416.25 |"));
}

TEST_CASE("the one-way JSON keeps the documented keys, order, layout and number format") {
  // Pinned from the output of `depthcue analyze t.csv --dv v --factor g --where k=x --test all
  // --format json` before the reports library existed (docs/analyze-json.md).
  const OneWayReport r = reports::oneWayReport(
      results::parseCsv("g,v,k\na,1,x\na,3,x\nb,2,x\nb,6,x\nc,5,x\n", "t.csv"), "v", "g",
      {results::RowFilter{"k", "x"}}, *reports::testChoiceNamed("all"));
  CHECK(reports::render(r, Format::Json) ==
        "{\n"
        "  \"dv\": \"v\",\n"
        "  \"factor\": \"g\",\n"
        "  \"files\": [\"t.csv\"],\n"
        "  \"where\": [{\"column\": \"k\", \"value\": \"x\"}],\n"
        "  \"rows\": 5,\n"
        "  \"excluded_missing\": 0,\n"
        "  \"groups\": [\n"
        "    {\"name\": \"a\", \"n\": 2, \"mean\": 2, \"sd\": 1.4142135623730951, \"sem\": 1, "
        "\"ci_low\": -10.706204736174694, \"ci_high\": 14.706204736174694},\n"
        "    {\"name\": \"b\", \"n\": 2, \"mean\": 4, \"sd\": 2.8284271247461903, \"sem\": 2, "
        "\"ci_low\": -21.412409472349388, \"ci_high\": 29.412409472349388},\n"
        "    {\"name\": \"c\", \"n\": 1, \"mean\": 5, \"sd\": null, \"sem\": null, \"ci_low\": "
        "null, \"ci_high\": null}\n"
        "  ],\n"
        "  \"anova\": {\"df_between\": 2, \"df_within\": 2, \"ss_between\": 7.2000000000000002, "
        "\"ss_within\": 10, \"ms_between\": 3.6000000000000001, \"ms_within\": 5, \"f\": "
        "0.71999999999999997, \"p\": 0.58139534883720934, \"r2\": 0.41860465116279072, "
        "\"eta2\": 0.41860465116279072, \"omega2\": -0.12612612612612611, \"resid_sd\": "
        "2.2360679774997898},\n"
        "  \"welch\": null,\n"
        // No group has three values: Levene and Brown-Forsythe are undefined (issue 15), so
        // null with the reason in the notes, not F = inf.
        "  \"levene\": null,\n"
        "  \"brown_forsythe\": null,\n"
        "  \"notes\": [\"not computed: Welch's ANOVA: group 'c' has a single value; every group "
        "needs at least two to estimate its variance\", \"not computed: Levene's test: undefined "
        "when no group has more than two values (the absolute deviations from a group's mean "
        "are then equal by construction)\", \"not computed: Brown-Forsythe test: undefined when "
        "no group has more than two values (the absolute deviations from a group's median are "
        "then equal by construction)\"],\n"
        // The interval of the population eta^2 from the noncentral F: F(2, 2) = 0.72 leaves
        // its lower end at 0.
        "  \"eta2_interval\": {\"confidence\": 0.94999999999999996, \"ncp_low\": 0, "
        "\"ncp_high\": 9.6940957713288878, \"low\": 0, \"high\": 0.65972727564795119},\n"
        "  \"apa\": \"F(2, 2) = 0.72, p = .581, eta^2 = .42, 95% CI [.00, .66]\",\n"
        "  \"marginal_means\": [],\n"
        "  \"post_hoc\": null,\n"
        "  \"pairs\": []\n"
        "}\n");
}

TEST_CASE("an F too large for the noncentral F keeps its ANOVA table and notes the interval") {
  // Means 100 apart, noise 1e-4: F of about 1e12.
  const OneWayReport r = reportOf("g,v\na,100\na,100.0001\nb,200\nb,200.0001\nc,300\n"
                                  "c,300.0001\n",
                                  "v", "g");
  CHECK(r.anova.f > 1e11);
  if (!r.eta2Interval) {
    REQUIRE(r.notes.size() == 1);
    CHECK_THAT(r.notes.front(), Catch::StartsWith("not computed: eta^2 interval at F(2, 3) = "));
  } else {
    CHECK(r.eta2Interval->high <= 1.0);
    CHECK(r.eta2Interval->low > 0.99);
  }
  CHECK_THAT(reports::render(r, Format::Text), Catch::Contains("Residuals"));
}

TEST_CASE("a post-hoc choice adds the marginal means and every pair in all four formats") {
  const std::string csv = "display,score\nlf,10\nlf,12\nlf,11\nlf,14\nmon,8\nmon,9\nmon,7\n"
                          "stereo,12\nstereo,15\nstereo,13\nstereo,16\nstereo,14\n";
  reports::TestChoice tukey;
  tukey.postHoc = analysis::PairwiseMethod::Tukey;
  const OneWayReport r =
      reports::oneWayReport(results::parseCsv(csv, "t.csv"), "score", "display", {}, tukey);
  REQUIRE(r.comparisons);
  REQUIRE(r.comparisons->pairs.size() == 3);
  REQUIRE(r.marginalMeans.size() == 3);
  // The report carries the analysis's numbers unchanged.
  const std::vector<analysis::Group> groups = {
      {"lf", {10, 12, 11, 14}}, {"mon", {8, 9, 7}}, {"stereo", {12, 15, 13, 16, 14}}};
  const analysis::PairwiseComparisons direct =
      analysis::pairwiseComparisons(groups, analysis::PairwiseMethod::Tukey);
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(r.comparisons->pairs[i].pAdjusted == direct.pairs[i].pAdjusted);
    CHECK(*r.comparisons->pairs[i].ciLow == *direct.pairs[i].ciLow);
  }
  const std::string text = reports::render(r, Format::Text);
  CHECK_THAT(text, Catch::Contains("Estimated marginal means (pooled SE, df 9)\ndisplay"));
  CHECK_THAT(text, Catch::Contains("Tukey HSD (Tukey-Kramer for unequal n); 95% simultaneous "
                                   "intervals, q(95%; 3, 9) = 3.94"));
  CHECK_THAT(text, Catch::Contains("\nmon - lf "));
  CHECK_THAT(text, Catch::Contains("\nstereo - mon "));
  CHECK_THAT(text, Catch::Contains("APA: F(2, 9) = "));
  const std::string json = reports::render(r, Format::Json);
  CHECK_THAT(json, Catch::Contains("\"post_hoc\": {\"method\": \"tukey\", \"adjust\": \"none\", "
                                   "\"confidence\": 0.94999999999999996, \"critical_q\": 3.9"));
  CHECK_THAT(json, Catch::Contains("\"pairs\": [\n    {\"first\": \"lf\", \"second\": \"mon\", "
                                   "\"difference\": -3.75, "));
  const results::Table table = results::parseCsv(reports::render(r, Format::Csv), "out.csv");
  std::size_t pairRows = 0, emmeanRows = 0;
  for (std::size_t row = 0; row < table.rowCount(); ++row) {
    pairRows += table.cell(row, 0) == "pair_tukey";
    emmeanRows += table.cell(row, 0) == "emmean";
  }
  CHECK(pairRows == 3);
  CHECK(emmeanRows == 3);
  CHECK_THAT(reports::render(r, Format::Markdown),
             Catch::Contains("| contrast | diff | SE | q | df | lwr | upr | p adj |"));

  reports::TestChoice bonferroni;
  bonferroni.postHoc = analysis::PairwiseMethod::WelchT;
  bonferroni.adjust = analysis::PAdjust::Bonferroni;
  const std::string welch = reports::render(
      reports::oneWayReport(results::parseCsv(csv, "t.csv"), "score", "display", {}, bonferroni),
      Format::Text);
  CHECK_THAT(welch, Catch::Contains("pairwise Welch t-tests; Bonferroni-adjusted p over 3 pairs; "
                                    "95% intervals per pair, unadjusted"));
  CHECK_THAT(welch, Catch::Contains("contrast       diff        SE         t       df"));
}
