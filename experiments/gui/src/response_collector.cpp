#include "depthcue/gui/response_collector.hpp"

#include "depthcue/core/parse_number.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace depthcue::gui {

ResponseCollector::ResponseCollector(const protocols::ResponseMapping& responses, EntryKind kind)
    : responses_(responses), kind_(kind) {}

void ResponseCollector::beginTrial() {
  onsetS_.reset();
  heldAtOnset_.clear();
  typed_.clear();
  problem_.clear();
  early_ = 0;
}

void ResponseCollector::stimulusOnset(double onsetS) {
  onsetS_ = onsetS;
  heldAtOnset_ = held_;
}

std::optional<experiments::Answer> ResponseCollector::answered(std::string response,
                                                               double timeS) const {
  experiments::Answer answer(std::move(response), (timeS - *onsetS_) * 1000.0);
  answer.responseS = timeS;
  answer.earlyResponses = early_;
  return answer;
}

std::optional<experiments::Answer> ResponseCollector::typedKey(std::string_view keyName,
                                                               double timeS) {
  const bool digit = keyName.size() == 1 && keyName[0] >= '0' && keyName[0] <= '9';
  if (digit || (kind_ == EntryKind::Text && (keyName == "." || keyName == "-"))) {
    if (typed_.size() < 12) {
      typed_ += keyName;
      problem_.clear();
    }
    return std::nullopt;
  }
  if (keyName == "Backspace") {
    if (!typed_.empty()) {
      typed_.pop_back();
    }
    problem_.clear();
    return std::nullopt;
  }
  if (keyName != "Return" && keyName != "Enter") {
    return std::nullopt;
  }
  if (typed_.empty()) {
    problem_ = "type a number first";
    return std::nullopt;
  }
  if (kind_ == EntryKind::Number) {
    const auto parsed = parseInteger(typed_);
    const auto& range = *responses_.number;
    if (!parsed || *parsed < range.min || *parsed > range.max) {
      problem_ = fmt::format("answer with a number from {} to {}", range.min, range.max);
      return std::nullopt;
    }
    return answered(std::to_string(*parsed), timeS);
  }
  return answered(typed_, timeS);
}

std::optional<experiments::Answer> ResponseCollector::keyPressed(std::string_view keyName,
                                                                 bool autoRepeat, double timeS) {
  if (autoRepeat || keyName.empty()) {
    return std::nullopt;
  }
  held_.insert(std::string(keyName));
  // Before the first flip, or delivered after it but stamped before (a key pressed while the
  // first frame was drawn): no answer, counted, and held keys stay held.
  if (!onsetS_ || timeS < *onsetS_) {
    if (onsetS_) {
      heldAtOnset_.insert(std::string(keyName));
    }
    const bool isResponse =
        kind_ == EntryKind::Keys
            ? std::any_of(responses_.keys.begin(), responses_.keys.end(),
                          [&](const protocols::KeyResponse& k) { return k.key == keyName; })
            : (keyName.size() == 1 && keyName[0] >= '0' && keyName[0] <= '9');
    if (isResponse) {
      ++early_;
    }
    return std::nullopt;
  }
  if (heldAtOnset_.contains(keyName)) {
    return std::nullopt; // held since before the stimulus; a fresh press is needed
  }
  if (kind_ != EntryKind::Keys) {
    return typedKey(keyName, timeS);
  }
  for (const protocols::KeyResponse& k : responses_.keys) {
    if (k.key == keyName) {
      return answered(k.name, timeS);
    }
  }
  return std::nullopt;
}

void ResponseCollector::keyReleased(std::string_view keyName, bool autoRepeat) {
  if (autoRepeat) {
    return;
  }
  if (const auto it = held_.find(keyName); it != held_.end()) {
    held_.erase(it);
  }
  if (const auto it = heldAtOnset_.find(keyName); it != heldAtOnset_.end()) {
    heldAtOnset_.erase(it);
  }
}

} // namespace depthcue::gui
