#pragma once

// The accommodation question, from both ends: `depthcue display photograph` and `display
// focus-stack` (a simulated thin-lens camera in front of a display), and `depthcue analyze
// focus-stack` (the sharpness of each square across real or simulated photos).

#include "depthcue/app/command.hpp"

namespace depthcue::app {

int runDisplayPhotograph(Args& args, Streams& io);
int runDisplayFocusStack(Args& args, Streams& io);
int runAnalyzeFocusStack(Args& args, Streams& io);

extern const char* const kDisplayPhotographUsage;
extern const char* const kDisplayFocusStackUsage;
extern const char* const kAnalyzeFocusStackUsage;

} // namespace depthcue::app
