// d′, c and their standard errors against Macmillan & Creelman's worked values and against
// the formulas computed here with a normal quantile of the test's own (bisection on erfc).
#include "depthcue/analysis/signal_detection.hpp"
#include "depthcue/core/error.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace depthcue;
using namespace depthcue::analysis;

namespace {

double zOf(double p) {
  double lo = -40.0, hi = 40.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double phi(double x) {
  return std::exp(-0.5 * x * x) / std::sqrt(2.0 * M_PI);
}

} // namespace

TEST_CASE("yes/no d' and c of H = 0.8, F = 0.2 are 1.683 and 0 (Macmillan & Creelman)") {
  const YesNoDPrime r = yesNoDPrime(40, 10, 10, 40, RateCorrection::None);
  CHECK(r.hitRate == 0.8);
  CHECK(r.falseAlarmRate == 0.2);
  CHECK(r.dPrime.value == Approx(2.0 * 0.8416212335729143).epsilon(1e-14));
  CHECK(r.criterion.value == Approx(0.0).margin(1e-15));
  // var z(0.8) = 0.16 / (50 φ(z)²), twice over.
  const double v = 0.16 / (50.0 * phi(zOf(0.8)) * phi(zOf(0.8)));
  CHECK(r.dPrime.se == Approx(std::sqrt(2.0 * v)).epsilon(1e-12));
  CHECK(r.criterion.se == Approx(std::sqrt(2.0 * v) / 2.0).epsilon(1e-12));
  CHECK(r.dPrime.ciLow == Approx(r.dPrime.value - zOf(0.975) * r.dPrime.se).epsilon(1e-12));
  CHECK(r.dPrime.ciHigh == Approx(r.dPrime.value + zOf(0.975) * r.dPrime.se).epsilon(1e-12));
}

TEST_CASE("the log-linear correction adds 0.5 to counts and 1 to totals, for every cell") {
  // All 20 signal trials hit, 3 of 20 noise trials false alarms.
  const YesNoDPrime r = yesNoDPrime(20, 0, 3, 17);
  CHECK(r.hitRate == 20.5 / 21.0);
  CHECK(r.falseAlarmRate == 3.5 / 21.0);
  CHECK(r.dPrime.value == Approx(zOf(20.5 / 21.0) - zOf(3.5 / 21.0)).epsilon(1e-12));
  CHECK(r.criterion.value == Approx(-0.5 * (zOf(20.5 / 21.0) + zOf(3.5 / 21.0))).epsilon(1e-12));
  CHECK_THROWS_MATCHES(yesNoDPrime(20, 0, 3, 17, RateCorrection::None), DomainError,
                       Catch::Message("signal detection: hit rate 1 makes z infinite (so d' is); "
                                      "the log-linear correction avoids it"));
  CHECK_THROWS_MATCHES(yesNoDPrime(5, 5, 0, 10, RateCorrection::None), DomainError,
                       Catch::Message("signal detection: false-alarm rate 0 makes z infinite (so "
                                      "d' is); the log-linear correction avoids it"));
}

TEST_CASE("2AFC d' is √2 z(PC): PC = 0.76 gives d' ≈ 1 (Macmillan & Creelman's table)") {
  const TwoAfcDPrime r = twoAfcDPrime(76, 100, RateCorrection::None);
  CHECK(r.proportionCorrect == 0.76);
  CHECK(r.dPrime.value == Approx(std::sqrt(2.0) * zOf(0.76)).epsilon(1e-12));
  CHECK(r.dPrime.value == Approx(1.0).margin(0.002));
  const double d = phi(zOf(0.76));
  CHECK(r.dPrime.se == Approx(std::sqrt(2.0 * 0.76 * 0.24 / (100.0 * d * d))).epsilon(1e-12));
  // Below chance, d' is negative; at chance, 0.
  CHECK(twoAfcDPrime(50, 100, RateCorrection::None).dPrime.value == Approx(0.0).margin(1e-15));
  CHECK(twoAfcDPrime(30, 100, RateCorrection::None).dPrime.value < 0.0);
}

TEST_CASE("signal detection refuses counts that give no rate") {
  CHECK_THROWS_MATCHES(yesNoDPrime(0, 0, 3, 7), DomainError,
                       Catch::Message("signal detection: no signal trials (hits + misses = 0)"));
  CHECK_THROWS_MATCHES(
      yesNoDPrime(3, 7, 0, 0), DomainError,
      Catch::Message("signal detection: no noise trials (false alarms + correct rejections = 0)"));
  CHECK_THROWS_MATCHES(twoAfcDPrime(5, 0), DomainError,
                       Catch::Message("signal detection: no trials"));
  CHECK_THROWS_MATCHES(
      twoAfcDPrime(11, 10), DomainError,
      Catch::Message("signal detection: 11 correct of 10 trials is more than there were"));
  CHECK_THROWS_MATCHES(twoAfcDPrime(10, 10, RateCorrection::None), DomainError,
                       Catch::Message("signal detection: proportion correct 1 makes z infinite "
                                      "(so d' is); the log-linear correction avoids it"));
  CHECK_THROWS_MATCHES(yesNoDPrime(3, 7, 2, 8, RateCorrection::LogLinear, 1.0), DomainError,
                       Catch::Message("signal detection: confidence must be in (0, 1), got 1"));
}
