// The executable's registry: which commands, benchmarks and front ends this build has. It is
// compiled into the executable itself (not depthcue::app), so depthcue::app needs no Qt and
// the GUI pieces join only when DEPTHCUE_BUILD_GUI is ON.

#include "command_list.hpp"

#if DEPTHCUE_WITH_GUI
#include "front_ends_gui.hpp"
#endif

#include <vector>

namespace depthcue::app {

std::span<const Command> commands() {
  // The one readable list of subcommands, in the order --help shows them.
  // Running experiments first, then analysis, then stimuli and displays, then benchmarks.
  static const std::vector<Command> list = {
    runCommand(), // a subject's session
#if DEPTHCUE_WITH_GUI
    consoleCommand(), // the experimenter console
    screensCommand(), // the screens a subject window can use
#endif
    demoCommand(),        // the demo protocol for model subjects
    validateCommand(),    // check a protocol, list its trials
    renderCommand(),      // re-render one trial from its seed
    analyzeCommand(),     // pooled ANOVA and psychometric fits
    statsCommand(),       // p-values, power, binomial tests
    stimulusCommand(),    // generate stimuli from seeds
    displayCommand(),     // display models, analytics, simulation
    renderSceneCommand(), // render a scene file through a display
    benchCommand(),       // benchmarks
  };
  return list;
}

} // namespace depthcue::app
