#include "command_list.hpp"

#include <vector>

namespace depthcue::app {

std::span<const Command> commands() {
  // The one readable list of subcommands, in the order --help shows them.
  static const std::vector<Command> list = {
      analyzeCommand(),  benchCommand(), displayCommand(), renderSceneCommand(), statsCommand(),
      stimulusCommand(), demoCommand(),  renderCommand(),  runCommand(),         validateCommand(),
  };
  return list;
}

} // namespace depthcue::app
