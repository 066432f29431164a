#pragma once

// Subcommands that render through a display: `depthcue render-scene`, and the `simulate` and
// `distortion-test` actions of `depthcue display` (display_command.cpp dispatches to them).

#include "depthcue/app/command.hpp"

namespace depthcue::app {

int runDisplaySimulate(Args& args, Streams& io);
int runDisplayDistortionTest(Args& args, Streams& io);

extern const char* const kDisplaySimulateUsage;
extern const char* const kDisplayDistortionTestUsage;

} // namespace depthcue::app
