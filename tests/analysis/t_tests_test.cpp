// t-tests against R's t.test on Student's sleep data, and their effect sizes against the
// definitions (the noncentral-t inversion, Hedges' J from std::lgamma).
#include "depthcue/analysis/t_tests.hpp"
#include "depthcue/analysis/tests.hpp"
#include "depthcue/core/error.hpp"

#include <boost/math/distributions/non_central_t.hpp>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

using namespace depthcue;
using namespace depthcue::analysis;

namespace {

const std::vector<double> sleep1 = {0.7, -1.6, -0.2, -1.2, -0.1, 3.4, 3.7, 0.8, 0.0, 2.0};
const std::vector<double> sleep2 = {1.9, 0.8, 1.1, 0.1, -0.1, 4.4, 5.5, 1.6, 4.6, 3.4};

double ntCdf(double t, double df, double lambda) {
  return boost::math::cdf(boost::math::non_central_t_distribution<double>(df, lambda), t);
}

} // namespace

TEST_CASE("the four t-tests reproduce R's t.test on the sleep data") {
  // R: t.test(extra ~ group, data = sleep, var.equal = TRUE): t = -1.8608, df = 18,
  // p-value = 0.07919, 95 % CI -3.363874 0.203874.
  const TTestResult student = twoSampleTTest(sleep1, sleep2, false);
  CHECK(student.t == Approx(-1.8608).margin(5e-5));
  CHECK(student.df == 18.0);
  CHECK(student.p == Approx(0.07919).margin(5e-6));
  CHECK(student.ciLow == Approx(-3.363874).margin(5e-7));
  CHECK(student.ciHigh == Approx(0.203874).margin(5e-7));
  // Welch: the same numbers as the existing welchTTest (checked against R there).
  const TTestResult welch = twoSampleTTest(sleep1, sleep2, true);
  const WelchTTest reference = welchTTest({"1", sleep1}, {"2", sleep2});
  CHECK(welch.t == Approx(reference.t).epsilon(1e-14));
  CHECK(welch.df == Approx(reference.df).epsilon(1e-14));
  CHECK(welch.p == Approx(reference.p).epsilon(1e-12));
  // R: t.test(sleep1, sleep2, paired = TRUE): t = -4.0621, df = 9, p-value = 0.002833,
  // 95 % CI -2.4598858 -0.7001142.
  const TTestResult paired = pairedTTest(sleep1, sleep2);
  CHECK(paired.t == Approx(-4.0621).margin(5e-5));
  CHECK(paired.df == 9.0);
  CHECK(paired.p == Approx(0.002833).margin(5e-7));
  CHECK(paired.ciLow == Approx(-2.4598858).margin(5e-8));
  CHECK(paired.ciHigh == Approx(-0.7001142).margin(5e-8));
  CHECK(paired.estimate == Approx(-1.58).epsilon(1e-14));
  // R: t.test(sleep1): t = 1.3257, df = 9, p-value = 0.2176, 95 % CI -0.5297804 2.0297804.
  const TTestResult one = oneSampleTTest(sleep1, 0.0);
  CHECK(one.t == Approx(1.3257).margin(5e-5));
  CHECK(one.p == Approx(0.2176).margin(5e-5));
  CHECK(one.ciLow == Approx(-0.5297804).margin(5e-8));
  CHECK(one.ciHigh == Approx(2.0297804).margin(5e-8));
}

TEST_CASE("Cohen's d and Hedges' g follow their definitions") {
  const TTestResult paired = pairedTTest(sleep1, sleep2);
  // d_z = mean difference / SD of the differences = t / √n.
  CHECK(paired.cohenD == Approx(paired.t / std::sqrt(10.0)).epsilon(1e-13));
  const TTestResult student = twoSampleTTest(sleep1, sleep2, false);
  // Two groups: d = t √(1/n1 + 1/n2).
  CHECK(student.cohenD == Approx(student.t * std::sqrt(0.2)).epsilon(1e-13));
  // J(df) = Γ(df/2) / (√(df/2) Γ((df − 1)/2)), here from std::lgamma; ≈ 1 − 3/(4 df − 1).
  for (const double df : {2.0, 9.0, 18.0, 1000.0}) {
    const double j =
        std::exp(std::lgamma(df / 2.0) - std::lgamma((df - 1.0) / 2.0)) / std::sqrt(df / 2.0);
    CHECK(hedgesJ(df) == Approx(j).epsilon(1e-12));
    CHECK(hedgesJ(df) == Approx(1.0 - 3.0 / (4.0 * df - 1.0)).margin(0.02));
  }
  CHECK(student.hedgesG == Approx(hedgesJ(18.0) * student.cohenD).epsilon(1e-15));
  CHECK(student.gCiLow == Approx(hedgesJ(18.0) * student.dCiLow).epsilon(1e-15));
  // One degree of freedom: g is undefined.
  CHECK(std::isnan(oneSampleTTest(std::vector<double>{1.0, 2.0}, 0.0).hedgesG));
}

TEST_CASE("d's interval inverts the noncentral t at the observed t") {
  for (const TTestResult& r : {pairedTTest(sleep1, sleep2), twoSampleTTest(sleep1, sleep2, false),
                               twoSampleTTest(sleep1, sleep2, true), oneSampleTTest(sleep1, 0.0)}) {
    const double scale =
        r.n2 == 0 || r.kind == TTestKind::Paired
            ? std::sqrt(static_cast<double>(r.n1))
            : std::sqrt(static_cast<double>(r.n1 * r.n2) / static_cast<double>(r.n1 + r.n2));
    const double df = r.kind == TTestKind::Welch ? static_cast<double>(r.n1 + r.n2 - 2) : r.df;
    const double t = r.cohenD * scale;
    INFO("d " << r.cohenD << " [" << r.dCiLow << ", " << r.dCiHigh << "]");
    CHECK(ntCdf(t, df, r.dCiLow * scale) == Approx(0.975).margin(1e-10));
    CHECK(ntCdf(t, df, r.dCiHigh * scale) == Approx(0.025).margin(1e-10));
    CHECK(r.dCiLow < r.cohenD);
    CHECK(r.dCiHigh > r.cohenD);
    // Close to the large-sample d ± 1.96 √(1/c² + d² / (2 df)).
    const double se = std::sqrt(1.0 / (scale * scale) + r.cohenD * r.cohenD / (2.0 * df));
    CHECK(r.dCiLow == Approx(r.cohenD - 1.959964 * se).margin(0.15));
    CHECK(r.dCiHigh == Approx(r.cohenD + 1.959964 * se).margin(0.15));
  }
}

TEST_CASE("t-tests refuse what they cannot compute, naming the test") {
  CHECK_THROWS_MATCHES(oneSampleTTest(std::vector<double>{1.0}, 0.0), DomainError,
                       Catch::Message("one-sample t-test: the sample has 1 value; it needs at "
                                      "least two"));
  CHECK_THROWS_MATCHES(oneSampleTTest(std::vector<double>{2.0, 2.0}, 0.0), DomainError,
                       Catch::Message("one-sample t-test: the values do not vary, so t is "
                                      "undefined"));
  CHECK_THROWS_MATCHES(pairedTTest(std::vector<double>{1, 2, 3}, std::vector<double>{1, 2}),
                       DomainError,
                       Catch::Message("paired t-test: 3 values against 2; each needs its pair"));
  CHECK_THROWS_MATCHES(
      twoSampleTTest(std::vector<double>{1, 1}, std::vector<double>{3, 3}, false), DomainError,
      Catch::Message("Student's t-test: both groups have zero variance, so t is undefined"));
  CHECK_THROWS_MATCHES(
      twoSampleTTest(std::vector<double>{1, 2}, std::vector<double>{3, 4}, true, 1.5), DomainError,
      Catch::Message("Welch's t-test: confidence must be in (0, 1), got 1.5"));
}

TEST_CASE("data constant up to rounding are refused as R's 'essentially constant'") {
  // Differences 1, 1.0000000000000002, 1: an SD of 1e-16 is rounding, not a t of 1e16.
  CHECK_THROWS_MATCHES(
      pairedTTest(std::vector<double>{1.1, 2.2, 3.3}, std::vector<double>{0.1, 1.2, 2.3}),
      DomainError, Catch::Message("paired t-test: the values do not vary, so t is undefined"));
}
