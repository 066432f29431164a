#pragma once

#include "depthcue/app/command.hpp"

// Each subcommand's definition, one per src/<name>_command.cpp.
namespace depthcue::app {

const Command& analyzeCommand();
const Command& benchCommand();
const Command& displayCommand();
const Command& renderSceneCommand();
const Command& statsCommand();
const Command& stimulusCommand();

} // namespace depthcue::app
