#include "depthcue/analysis/signal_detection.hpp"

#include "boost_call.hpp"
#include "depthcue/core/error.hpp"

#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

namespace depthcue::analysis {

namespace {

double z(double p) {
  return detail::boostCall(fmt::format("normal quantile at p = {}", p), [&] {
    return boost::math::quantile(boost::math::normal_distribution<double>(), p);
  });
}

double density(double x) {
  return std::exp(-0.5 * x * x) / std::sqrt(2.0 * std::numbers::pi);
}

void checkConfidence(double confidence) {
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw DomainError(
        fmt::format("signal detection: confidence must be in (0, 1), got {}", confidence));
  }
}

// The rate of `count` in `total` trials, corrected where asked; `what` names it in messages.
double rate(std::size_t count, std::size_t total, RateCorrection correction, const char* what) {
  const auto k = static_cast<double>(count);
  const auto n = static_cast<double>(total);
  if (correction == RateCorrection::LogLinear) {
    return (k + 0.5) / (n + 1.0);
  }
  const double r = k / n;
  if (r == 0.0 || r == 1.0) {
    throw DomainError(fmt::format("signal detection: {} {} makes z infinite (so d' is); the "
                                  "log-linear correction avoids it",
                                  what, r));
  }
  return r;
}

// var z(R) for a rate R from `trials` trials.
double zVariance(double r, std::size_t trials) {
  const double d = density(z(r));
  return r * (1.0 - r) / (static_cast<double>(trials) * d * d);
}

Estimate estimate(double value, double variance, double confidence) {
  const double se = std::sqrt(variance);
  const double half = z(0.5 * (1.0 + confidence)) * se;
  return {value, se, value - half, value + half};
}

} // namespace

YesNoDPrime yesNoDPrime(std::size_t hits, std::size_t misses, std::size_t falseAlarms,
                        std::size_t correctRejections, RateCorrection correction,
                        double confidence) {
  checkConfidence(confidence);
  const std::size_t signal = hits + misses;
  const std::size_t noise = falseAlarms + correctRejections;
  if (signal == 0) {
    throw DomainError("signal detection: no signal trials (hits + misses = 0)");
  }
  if (noise == 0) {
    throw DomainError("signal detection: no noise trials (false alarms + correct rejections = 0)");
  }
  YesNoDPrime r;
  r.hitRate = rate(hits, signal, correction, "hit rate");
  r.falseAlarmRate = rate(falseAlarms, noise, correction, "false-alarm rate");
  const double zH = z(r.hitRate);
  const double zF = z(r.falseAlarmRate);
  const double variance = zVariance(r.hitRate, signal) + zVariance(r.falseAlarmRate, noise);
  r.dPrime = estimate(zH - zF, variance, confidence);
  r.criterion = estimate(-0.5 * (zH + zF), 0.25 * variance, confidence);
  return r;
}

TwoAfcDPrime twoAfcDPrime(std::size_t correct, std::size_t trials, RateCorrection correction,
                          double confidence) {
  checkConfidence(confidence);
  if (trials == 0) {
    throw DomainError("signal detection: no trials");
  }
  if (correct > trials) {
    throw DomainError(fmt::format(
        "signal detection: {} correct of {} trials is more than there were", correct, trials));
  }
  TwoAfcDPrime r;
  r.proportionCorrect = rate(correct, trials, correction, "proportion correct");
  r.dPrime = estimate(std::sqrt(2.0) * z(r.proportionCorrect),
                      2.0 * zVariance(r.proportionCorrect, trials), confidence);
  return r;
}

} // namespace depthcue::analysis
