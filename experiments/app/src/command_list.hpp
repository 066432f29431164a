#pragma once

#include "depthcue/app/command.hpp"

// Each subcommand's definition, one per src/<name>_command.cpp.
namespace depthcue::app {

const Command& benchCommand();

} // namespace depthcue::app
