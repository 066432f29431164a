#pragma once

// What every way of starting a session shares (the command line, the console, benchmarks):
// the protocol on a chosen display, and its controller configured.

#include "depthcue/experiments/controller.hpp"
#include "depthcue/experiments/trial_plan.hpp"
#include "depthcue/protocols/protocol.hpp"

#include <memory>
#include <optional>
#include <string>

namespace depthcue::experiments {

// The protocol, on `displayFile` instead of its own display when given.
protocols::Protocol loadProtocolOn(const std::string& protocolFile,
                                   const std::optional<std::string>& displayFile);

// The protocol's controller, configured (errors name the protocol's locations).
std::unique_ptr<Controller> configuredController(const protocols::Protocol& protocol);

// Checks every planned trial that has no adaptive track with controller.checkTrial(): a
// trial its controller cannot prepare fails here, at the protocol's <experiment> element,
// as "FILE:LINE:COL: trial N (seed S): ...", before any session file is created. Trial
// seeds follow the subject number, so a plan is checked for its own subject.
void checkPlannedTrials(const protocols::Protocol& protocol, const Controller& controller,
                        const TrialPlan& plan);

// The session's expected length in seconds, for planning: every planned trial's exposure plus
// the median answer time of the protocol's model observer for its display (2 s per answer
// where it has none). Breaks and screens are not counted.
double expectedSessionS(const protocols::Protocol& protocol, const TrialPlan& plan);

} // namespace depthcue::experiments
