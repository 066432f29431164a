#include "depthcue/experiments/session_setup.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/core/sha256.hpp"

#include <fmt/format.h>

namespace depthcue::experiments {

protocols::Protocol loadProtocolOn(const std::string& protocolFile,
                                   const std::optional<std::string>& displayFile) {
  protocols::Protocol protocol = protocols::loadProtocol(protocolFile);
  if (!displayFile) {
    return protocol;
  }
  return protocol.withDisplay(protocols::loadDisplay(*displayFile), sha256FileHex(*displayFile));
}

std::unique_ptr<Controller> configuredController(const protocols::Protocol& protocol) {
  std::unique_ptr<Controller> controller;
  try {
    controller = makeController(protocol.controller());
  } catch (InputError& e) {
    e.withLocation(protocol.experimentSourceLocation());
    throw;
  }
  controller->configure(protocol);
  return controller;
}

void checkPlannedTrials(const protocols::Protocol& protocol, const Controller& controller,
                        const TrialPlan& plan) {
  for (const PlannedTrial& trial : plan.trials) {
    if (trial.track) {
      continue; // its level is known only when its track hands it out
    }
    try {
      controller.checkTrial(controller.specify(plan, trial, std::nullopt));
    } catch (const InputError& e) {
      throw InputError(fmt::format("trial {} (seed {}): {}", trial.index + 1, trial.seed, e.what()),
                       protocol.experimentSourceLocation());
    } catch (const DomainError& e) {
      throw InputError(fmt::format("trial {} (seed {}): {}", trial.index + 1, trial.seed, e.what()),
                       protocol.experimentSourceLocation());
    }
  }
}

double expectedSessionS(const protocols::Protocol& protocol, const TrialPlan& plan) {
  double answerS = 2.0;
  for (const protocols::ModelObserverDefinition& m : protocol.modelObservers()) {
    if (m.display == protocol.display().kind()) {
      answerS = m.reactionTime.medianMs / 1000.0;
    }
  }
  return static_cast<double>(plan.trials.size()) * (plan.exposure.shownMs / 1000.0 + answerS);
}

} // namespace depthcue::experiments
