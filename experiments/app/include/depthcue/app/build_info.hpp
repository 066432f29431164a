#pragma once

#include <string_view>

namespace depthcue::app {

std::string_view versionString(); // semantic version of this build, e.g. "0.1.0"
std::string_view gitSha();        // short commit SHA, "-dirty" when built from changes

} // namespace depthcue::app
