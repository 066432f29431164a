#pragma once

// Subcommands that render through a display: `depthcue render-scene`, and the `simulate` and
// `distortion-test` actions of `depthcue display` (display_command.cpp dispatches to them).

#include "depthcue/app/command.hpp"
#include "depthcue/renderer/display_analytics.hpp"

#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace depthcue::app {

int runDisplaySimulate(Args& args, Streams& io);

// The option --NAME as three numbers (`shape` names them in the error), required.
glm::dvec3 vec3Option(Args& args, std::string_view name, std::string_view shape);
// "600,650,700" -> numbers, every one finite and > 0; else "--NAME: 'x' is not WHAT".
std::vector<double> positiveNumberList(Args& args, std::string_view name, const std::string& text,
                                       std::string_view what);

// The same, or nullopt when --NAME is not given.
std::optional<glm::dvec3> optionalVec3(Args& args, std::string_view name, std::string_view shape);
int runDisplayDistortionTest(Args& args, Streams& io);

// "projectors out of range: 3 (ids 0, 1, 95)" or "projectors out of range: none"; as JSON:
// renderer::projectorIdsJson.
std::string outOfRangeLine(const std::vector<renderer::ProjectorRange>& outOfRange);

extern const char* const kDisplaySimulateUsage;
extern const char* const kDisplayDistortionTestUsage;

} // namespace depthcue::app
