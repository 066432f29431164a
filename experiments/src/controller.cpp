#include "depthcue/experiments/controller.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/core/parse_number.hpp"
#include "depthcue/core/quoted_text.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace depthcue::experiments {

using protocols::RawParameter;
using protocols::XmlError;

std::string_view parameterTypeName(ParameterType type) {
  switch (type) {
  case ParameterType::Real:
    return "real";
  case ParameterType::Integer:
    return "integer";
  case ParameterType::Text:
    return "text";
  case ParameterType::RealList:
    return "real list";
  case ParameterType::Flag:
    return "flag";
  }
  return "?";
}

std::string ParameterInfo::rangeText() const {
  switch (type) {
  case ParameterType::Real:
    return realRange.describe();
  case ParameterType::Integer:
    return integerRange.describe();
  case ParameterType::Text: {
    std::string out;
    for (std::string_view c : choices) {
      out += fmt::format("{}{}", out.empty() ? "" : " | ", c);
    }
    return out;
  }
  case ParameterType::RealList:
    return fmt::format("{} numbers, each {}",
                       listCount == 0 ? std::string("1 or more") : std::to_string(listCount),
                       realRange.describe());
  case ParameterType::Flag:
    return "true | false";
  }
  return {};
}

const std::string* TrialSpec::parameter(std::string_view name) const {
  for (const auto& [key, value] : parameters) {
    if (key == name) {
      return &value;
    }
  }
  return nullptr;
}

std::string specNumber(double value) {
  return fmt::format("{:.17g}", value);
}

double specToNumber(std::string_view text) {
  const std::optional<double> value = parseDouble(text);
  requireState(value.has_value(), "specToNumber", "the spec text is not a number");
  return *value;
}

std::optional<std::string> Controller::doDerivedValue(std::string_view) const {
  return std::nullopt;
}

bool Controller::doAcceptsFactor(std::string_view) const {
  return false;
}

const ParameterInfo* Controller::find(std::string_view name) const {
  for (const ParameterInfo& p : parameters_) {
    if (p.name == name) {
      return &p;
    }
  }
  return nullptr;
}

std::string Controller::knownNames() const {
  std::string out;
  for (const ParameterInfo& p : parameters_) {
    out += fmt::format("{}{}", out.empty() ? "" : ", ", p.name);
  }
  return out;
}

std::string Controller::canonical(const ParameterInfo& info, const RawParameter& raw) {
  switch (info.type) {
  case ParameterType::Real:
    return specNumber(raw.number(info.realRange));
  case ParameterType::Integer:
    return std::to_string(raw.integer(info.integerRange));
  case ParameterType::Text: {
    // choice() wants an initializer list; check by hand with the same message shape.
    if (std::find(info.choices.begin(), info.choices.end(), raw.value) == info.choices.end()) {
      raw.fail(fmt::format("'{}' is not one of: {}", raw.value, info.rangeText()));
    }
    return raw.value;
  }
  case ParameterType::RealList: {
    const std::vector<double> values = raw.numbers(
        info.realRange,
        info.listCount == 0 ? std::nullopt : std::optional<std::size_t>(info.listCount));
    std::string out;
    for (double v : values) {
      out += fmt::format("{}{}", out.empty() ? "" : " ", specNumber(v));
    }
    return out;
  }
  case ParameterType::Flag:
    return raw.flag() ? "true" : "false";
  }
  return {};
}

void Controller::configure(const protocols::Protocol& protocol) {
  protocol_ = nullptr;
  if (protocol.controller() != info_.id) {
    throw XmlError(fmt::format("{}: protocol names controller '{}', not '{}'",
                               protocol.experimentLocation(), protocol.controller(), info_.id));
  }
  for (const RawParameter& raw : protocol.parameters()) {
    const ParameterInfo* info = find(raw.name);
    if (info == nullptr) {
      raw.fail(fmt::format("not a parameter of {} (known: {})", info_.id, knownNames()));
    }
    (void)canonical(*info, raw);
  }
  for (const protocols::Factor& factor : protocol.factors()) {
    const ParameterInfo* info = find(factor.name);
    if (info == nullptr) {
      if (doAcceptsFactor(factor.name)) {
        continue;
      }
      throw XmlError(fmt::format("{}: factor '{}' is not a parameter of {} (known: {})",
                                 factor.location, factor.name, info_.id, knownNames()));
    }
    for (const std::string& level : factor.levels) {
      (void)canonical(*info, RawParameter{factor.name, level, factor.location});
    }
  }
  std::vector<std::string> driven;
  if (const auto& adaptive = protocol.adaptive()) {
    for (const protocols::AdaptiveTrack& track : adaptive->tracks) {
      const ParameterInfo* info = find(track.parameter());
      const std::string location =
          std::visit([](const auto& d) { return d.location; }, track.procedure);
      if (info == nullptr || !info->drivable) {
        std::string drivable;
        for (const ParameterInfo& p : parameters_) {
          if (p.drivable) {
            drivable += fmt::format("{}{}", drivable.empty() ? "" : ", ", p.name);
          }
        }
        throw XmlError(fmt::format(
            "{}: adaptive track '{}': parameter '{}' cannot be driven by {} (drivable: {})",
            location, track.id(), track.parameter(), info_.id,
            drivable.empty() ? std::string("none") : drivable));
      }
      driven.push_back(track.parameter());
    }
  }
  protocol_ = std::make_shared<const protocols::Protocol>(protocol);
  for (const ParameterInfo& info : parameters_) {
    if (!info.required || protocol.parameter(info.name) != nullptr ||
        std::find(driven.begin(), driven.end(), info.name) != driven.end()) {
      continue;
    }
    const auto& factors = protocol.factors();
    if (std::any_of(factors.begin(), factors.end(),
                    [&](const protocols::Factor& f) { return f.name == info.name; })) {
      continue;
    }
    protocol_ = nullptr;
    throw XmlError(fmt::format("{}: parameter '{}' is required by {} ({})",
                               protocol.experimentLocation(), info.name, info_.id,
                               info.description));
  }
  try {
    doConfigure();
  } catch (...) {
    protocol_ = nullptr;
    throw;
  }
}

TrialSpec Controller::specify(const TrialPlan& plan, const PlannedTrial& trial,
                              std::optional<double> adaptiveLevel) const {
  requireState(configured(), "Controller::specify", "configure() the controller first");
  requireState(trial.condition < plan.conditions.size(), "Controller::specify",
               "the trial's condition is not one of the plan's");
  const PlannedCondition& condition = plan.conditions[trial.condition];
  TrialSpec spec;
  spec.trialIndex = trial.index;
  spec.seed = trial.seed;
  spec.block = trial.block;
  spec.practice = trial.practice;
  spec.condition = trial.condition;
  for (std::size_t f = 0; f < condition.factors.size(); ++f) {
    spec.conditionLevels.emplace_back(condition.factors[f], condition.levels[f]);
  }
  std::string drivenName;
  if (trial.track) {
    requireState(adaptiveLevel.has_value(), "Controller::specify",
                 "an adaptive trial needs the level its track chose");
    const auto& track = protocol_->adaptive()->tracks.at(*trial.track);
    spec.adaptive = track.id();
    drivenName = track.parameter();
    spec.level = adaptiveLevel;
  } else if (trial.fixedLevel) {
    // Practice of an adaptive design: the protocol's practice level for the driven parameter.
    const auto& tracks = protocol_->adaptive()->tracks;
    if (!tracks.empty()) {
      drivenName = tracks.front().parameter();
      spec.level = trial.fixedLevel;
    }
  }
  for (const ParameterInfo& info : parameters_) {
    std::optional<std::string> value;
    if (!drivenName.empty() && info.name == drivenName) {
      value = specNumber(*spec.level);
    } else if (const std::string* level = condition.level(info.name)) {
      value = canonical(info, RawParameter{std::string(info.name), *level, ""});
    } else if (const RawParameter* raw = protocol_->parameter(info.name)) {
      value = canonical(info, *raw);
    } else if (!info.defaultValue.empty()) {
      value = std::string(info.defaultValue);
    } else {
      value = doDerivedValue(info.name);
    }
    if (value) {
      spec.parameters.emplace_back(std::string(info.name), *value);
    }
  }
  return spec;
}

PreparedTrial Controller::prepare(const TrialSpec& spec) const {
  requireState(configured(), "Controller::prepare", "configure() the controller first");
  return doPrepare(spec);
}

void Controller::checkTrial(const TrialSpec& spec) const {
  requireState(configured(), "Controller::checkTrial", "configure() the controller first");
  doCheckTrial(spec);
}

Score Controller::score(const PreparedTrial& trial, const Answer& answer) const {
  requireState(configured(), "Controller::score", "configure() the controller first");
  const protocols::ResponseMapping& responses = protocol_->responses();
  if (!responses.keys.empty() && responses.key(answer.response) == nullptr) {
    std::string names;
    for (const auto& k : responses.keys) {
      names += fmt::format("{}{}", names.empty() ? "" : ", ", k.name);
    }
    throw InputError(
        fmt::format("response {} is not one of: {}", quotedText(answer.response), names));
  }
  if (responses.number) {
    const std::string& text = answer.response;
    const std::optional<long long> value = parseInteger(text);
    if (!value || *value < responses.number->min || *value > responses.number->max) {
      throw InputError(fmt::format("response {} is not a whole number in [{}, {}]",
                                   quotedText(text), responses.number->min, responses.number->max));
    }
  }
  return doScore(trial, answer);
}

} // namespace depthcue::experiments
