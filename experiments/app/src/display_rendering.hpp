#pragma once

// Subcommands that render through a display: `depthcue render-scene`, and the `simulate` and
// `distortion-test` actions of `depthcue display` (display_command.cpp dispatches to them).

#include "depthcue/app/command.hpp"
#include "depthcue/renderer/display_analytics.hpp"

#include <string>
#include <vector>

namespace depthcue::app {

int runDisplaySimulate(Args& args, Streams& io);
int runDisplayDistortionTest(Args& args, Streams& io);

// "projectors out of range: 3 (ids 0, 1, 95)" or "projectors out of range: none"; as JSON:
// renderer::projectorIdsJson.
std::string outOfRangeLine(const std::vector<renderer::ProjectorRange>& outOfRange);

extern const char* const kDisplaySimulateUsage;
extern const char* const kDisplayDistortionTestUsage;

} // namespace depthcue::app
