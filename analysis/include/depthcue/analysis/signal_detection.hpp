#pragma once

// Signal detection theory's sensitivity and bias from counts (Macmillan & Creelman, Detection
// Theory: A User's Guide, 2nd ed., 2005): yes/no d′ = z(H) − z(F) and criterion
// c = −(z(H) + z(F)) / 2; two-alternative forced choice d′ = √2 z(PC). z is the standard
// normal quantile.
//
// Rates of 0 or 1 make z infinite. The log-linear correction (Hautus, 1995) adds 0.5 to each
// count and 1 to each trial total before the rates are taken, for every cell alike, so no
// rate is extreme and the bias it adds is the smallest of the usual corrections.
//
// Standard errors follow Gourevitch & Galanter (1967) as Macmillan & Creelman give them:
// var z(R) = R(1 − R) / (N φ(z(R))²) for a rate R from N trials (N the trials given, the
// rate the corrected one), var d′ = var z(H) + var z(F), var c = var d′ / 4; 2AFC:
// var d′ = 2 PC(1 − PC) / (N φ(z(PC))²). Intervals are estimate ± z((1 + confidence) / 2) SE.

#include <cstddef>

namespace depthcue::analysis {

enum class RateCorrection { None, LogLinear };

struct Estimate {
  double value = 0.0, se = 0.0, ciLow = 0.0, ciHigh = 0.0;
};

struct YesNoDPrime {
  double hitRate = 0.0, falseAlarmRate = 0.0; // as used (corrected where asked)
  Estimate dPrime, criterion;
};

// Throws DomainError for no signal or no noise trials, and, without correction, for a rate
// of 0 or 1 ("hit rate 1 makes d′ infinite; the log-linear correction avoids it").
YesNoDPrime yesNoDPrime(std::size_t hits, std::size_t misses, std::size_t falseAlarms,
                        std::size_t correctRejections,
                        RateCorrection correction = RateCorrection::LogLinear,
                        double confidence = 0.95);

struct TwoAfcDPrime {
  double proportionCorrect = 0.0; // as used
  Estimate dPrime;
};

// Throws DomainError for no trials, correct > trials, and, without correction, PC of 0 or 1.
TwoAfcDPrime twoAfcDPrime(std::size_t correct, std::size_t trials,
                          RateCorrection correction = RateCorrection::LogLinear,
                          double confidence = 0.95);

} // namespace depthcue::analysis
