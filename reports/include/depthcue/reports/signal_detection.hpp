#pragma once

// The text and JSON of `depthcue stats dprime` and `stats dprime-2afc`.

#include "depthcue/analysis/signal_detection.hpp"
#include "depthcue/reports/json_layout.hpp"

#include <cstddef>
#include <string>

namespace depthcue::reports {

struct YesNoReport {
  std::size_t hits = 0, misses = 0, falseAlarms = 0, correctRejections = 0;
  analysis::RateCorrection correction = analysis::RateCorrection::LogLinear;
  double confidence = 0.95;
  analysis::YesNoDPrime result;
};

struct TwoAfcReport {
  std::size_t correct = 0, trials = 0;
  analysis::RateCorrection correction = analysis::RateCorrection::LogLinear;
  double confidence = 0.95;
  analysis::TwoAfcDPrime result;
};

// One line of counts and rates, then d' (and c) with SE and interval, 7 significant digits.
std::string yesNoText(const YesNoReport& report);
std::string twoAfcText(const TwoAfcReport& report);
// Every number at 17 digits; keys in docs/analyze-json.md.
Json toJson(const YesNoReport& report);
Json toJson(const TwoAfcReport& report);

} // namespace depthcue::reports
