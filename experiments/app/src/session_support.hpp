#pragma once

// What `depthcue run`, `render` and `demo` share: loading a protocol on a chosen display,
// configuring its controller, choosing the observer, printing progress.

#include "depthcue/app/command.hpp"
#include "depthcue/experiments/controller.hpp"
#include "depthcue/experiments/observer.hpp"
#include "depthcue/experiments/session.hpp"
#include "depthcue/experiments/session_setup.hpp"
#include "depthcue/protocols/protocol.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace depthcue::app {

using experiments::configuredController;
using experiments::loadProtocolOn;

// "model" gives the protocol's model observer for the display; experiments without answers
// take the experimenter's entries (`focusSettings`, else the focusSetting factor). "image"
// gives the image-computable observer (experiments/image_observer.hpp).
std::unique_ptr<experiments::Observer> makeObserver(const Args& args, const std::string& name,
                                                    const protocols::Protocol& protocol,
                                                    const experiments::Controller& controller,
                                                    const std::string& subjectId,
                                                    std::vector<std::string> focusSettings);

// "trial 3/40  block 1  depthMm=20  level 20  expected left  response right  correct 0
//  rt 512.3 ms  digest 0123456789abcdef"
std::string progressLine(const experiments::TrialProgress& progress);

// The last lines of a session (a torn tail dropped on resume, how it ended) and the exit
// code: 1 for an aborted (resumable) one. The same for both observers.
int reportEnd(const experiments::SessionResult& result, Streams& io);

} // namespace depthcue::app
