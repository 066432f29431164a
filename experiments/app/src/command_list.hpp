#pragma once

#include "depthcue/app/command.hpp"

// Each subcommand's definition, one per src/<name>_command.cpp.
namespace depthcue::app {

const Command& analyzeCommand();
const Command& benchCommand();
const Command& demoCommand();
const Command& displayCommand();
const Command& renderCommand();
const Command& renderSceneCommand();
const Command& runCommand();
const Command& statsCommand();
const Command& stimulusCommand();
const Command& validateCommand();

} // namespace depthcue::app
