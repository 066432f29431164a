#include "depthcue/reports/signal_detection.hpp"

#include <fmt/format.h>

namespace depthcue::reports {

namespace {

const char* correctionName(analysis::RateCorrection c) {
  return c == analysis::RateCorrection::LogLinear ? "log-linear" : "none";
}

std::string estimateText(const char* name, const analysis::Estimate& e, double confidence) {
  return fmt::format("{} = {:.7g} (SE {:.7g}; {:g}% CI [{:.7g}, {:.7g}])\n", name, e.value, e.se,
                     confidence * 100.0, e.ciLow, e.ciHigh);
}

Json estimateJson(const analysis::Estimate& e) {
  return Json{{"value", e.value}, {"se", e.se}, {"ci", Json::array({e.ciLow, e.ciHigh})}};
}

} // namespace

std::string yesNoText(const YesNoReport& r) {
  return fmt::format("yes/no: {} hits, {} misses, {} false alarms, {} correct rejections; "
                     "correction {}: hit rate {:.7g}, false-alarm rate {:.7g}\n",
                     r.hits, r.misses, r.falseAlarms, r.correctRejections,
                     correctionName(r.correction), r.result.hitRate, r.result.falseAlarmRate) +
         estimateText("d'", r.result.dPrime, r.confidence) +
         estimateText("c", r.result.criterion, r.confidence);
}

std::string twoAfcText(const TwoAfcReport& r) {
  return fmt::format("2AFC: {} correct of {}; correction {}: proportion correct {:.7g}\n",
                     r.correct, r.trials, correctionName(r.correction),
                     r.result.proportionCorrect) +
         estimateText("d'", r.result.dPrime, r.confidence);
}

Json toJson(const YesNoReport& r) {
  return Json{{"computation", "dprime"},
              {"hits", r.hits},
              {"misses", r.misses},
              {"false_alarms", r.falseAlarms},
              {"correct_rejections", r.correctRejections},
              {"correction", correctionName(r.correction)},
              {"confidence", r.confidence},
              {"hit_rate", r.result.hitRate},
              {"false_alarm_rate", r.result.falseAlarmRate},
              {"dprime", estimateJson(r.result.dPrime)},
              {"criterion", estimateJson(r.result.criterion)}};
}

Json toJson(const TwoAfcReport& r) {
  return Json{{"computation", "dprime-2afc"},
              {"correct", r.correct},
              {"trials", r.trials},
              {"correction", correctionName(r.correction)},
              {"confidence", r.confidence},
              {"proportion_correct", r.result.proportionCorrect},
              {"dprime", estimateJson(r.result.dPrime)}};
}

} // namespace depthcue::reports
