#include "depthcue/experiments/model_observer.hpp"

#include "depthcue/analysis/psychometric.hpp"
#include "depthcue/core/error.hpp"
#include "depthcue/core/random.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace depthcue::experiments {

namespace {

analysis::PsychometricShape toShape(protocols::ModelShape shape) {
  switch (shape) {
  case protocols::ModelShape::Gauss:
    return analysis::PsychometricShape::Gauss;
  case protocols::ModelShape::Logistic:
    return analysis::PsychometricShape::Logistic;
  case protocols::ModelShape::Weibull:
    return analysis::PsychometricShape::Weibull;
  }
  return analysis::PsychometricShape::Gauss;
}

} // namespace

std::uint64_t fnv1a64(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

ModelObserver::ModelObserver(const protocols::Protocol& protocol, protocols::DisplayKind display,
                             std::string subjectId)
    : subjectId_(std::move(subjectId)), protocolName_(protocol.sourceName()) {
  const protocols::ModelObserverDefinition* definition = protocol.modelObserver(display);
  if (definition == nullptr) {
    throw InputError(
        fmt::format("{}: has no <model-observer display=\"{}\"> (needed by --observer model)",
                    protocol.sourceName(), protocols::displayKindName(display)));
  }
  definition_ = *definition;
  for (const protocols::RawParameter& raw : definition_.parameters) {
    if (raw.name == "countErrorSd") {
      countErrorSd_ = raw.number(protocols::NumberRange::atLeast(0.0));
    } else {
      raw.fail("not a model observer parameter (known: countErrorSd)");
    }
  }
  observerSeed_ = deriveStreamSeed(definition_.seed, fnv1a64(subjectId_));
}

std::string ModelObserver::description() const {
  return fmt::format("model observer ({}, seed {}, subject {})",
                     protocols::displayKindName(definition_.display), definition_.seed, subjectId_);
}

double ModelObserver::pCorrect(const PreparedTrial& trial) const {
  if (const auto* accuracy = std::get_if<protocols::ModelAccuracy>(&definition_.answer)) {
    return accuracy->pCorrect;
  }
  const auto& psi = std::get<protocols::ModelPsychometric>(definition_.answer);
  if (!trial.stimulusLevel) {
    throw InputError(fmt::format("{}: {}: a psychometric model observer needs a stimulus level, "
                                 "and this experiment's trials have none (use <accuracy>)",
                                 protocolName_, definition_.location));
  }
  return analysis::psychometricValue(toShape(psi.shape), *trial.stimulusLevel, psi.mu, psi.sigma,
                                     psi.guess, psi.lapse);
}

std::optional<Answer> ModelObserver::answer(const ObserverQuestion& question) {
  Random random(deriveTrialSeed(observerSeed_, question.spec.trialIndex));
  const bool correct = random.chance(pCorrect(question.trial));
  Answer answer;
  const protocols::ResponseMapping& responses = question.responses;
  if (!responses.keys.empty()) {
    if (correct) {
      answer.response = question.trial.expected;
    } else {
      std::vector<std::string> wrong;
      for (const auto& key : responses.keys) {
        if (key.name != question.trial.expected) {
          wrong.push_back(key.name);
        }
      }
      answer.response = wrong.empty() ? question.trial.expected
                                      : wrong[static_cast<std::size_t>(random.below(wrong.size()))];
    }
  } else if (responses.number && question.trial.expectedNumber) {
    const long long truth = *question.trial.expectedNumber;
    long long count = truth;
    if (!correct) {
      const long long offset = 1 + std::llabs(std::llround(countErrorSd_ * random.normal()));
      const long long sign = random.below(2) == 0 ? -1 : 1;
      const long long low = responses.number->min;
      const long long high = responses.number->max;
      const auto inside = [&](long long c) { return c >= low && c <= high; };
      count = truth + sign * offset;
      if (!inside(count)) {
        count = truth - sign * offset;
      }
      if (!inside(count)) {
        // Both sides leave the range: the far bound on the side with more room, so a wrong
        // answer stays wrong (only a range of one value forces the truth).
        count = (high - truth >= truth - low) ? high : low;
      }
    }
    answer.response = std::to_string(count);
  } else {
    throw InputError(fmt::format("{}: the model observer cannot answer this protocol's responses",
                                 protocolName_));
  }
  const protocols::ModelReactionTime& rt = definition_.reactionTime;
  answer.reactionTimeMs = rt.medianMs * std::exp(rt.spread * random.normal());
  return answer;
}

ListedSettingsObserver::ListedSettingsObserver(std::vector<std::string> settings)
    : settings_(std::move(settings)) {}

std::string ListedSettingsObserver::description() const {
  return settings_.empty()
             ? std::string("experimenter entries from the protocol's focusSetting")
             : fmt::format("experimenter entries from --focus-settings ({})", settings_.size());
}

std::optional<Answer> ListedSettingsObserver::answer(const ObserverQuestion& question) {
  if (!settings_.empty()) {
    // Indexed by the trial's index in the plan, not by call order: a resumed session starts
    // in the middle of the plan and must still get each trial's own entry.
    const std::size_t index = question.spec.trialIndex;
    if (index >= settings_.size()) {
      throw InputError(fmt::format("--focus-settings lists {} settings; trial {} has none",
                                   settings_.size(), index));
    }
    return Answer{settings_[index]};
  }
  for (const auto& [factor, level] : question.spec.conditionLevels) {
    if (factor == "focusSetting") {
      return Answer{level};
    }
  }
  throw InputError(fmt::format("trial {}: no focus setting: the protocol has no focusSetting "
                               "factor and no --focus-settings were given",
                               question.spec.trialIndex));
}

} // namespace depthcue::experiments
