#pragma once

// Runs the real `depthcue` binary as a child process for end-to-end tests of the command line.

#include <string>
#include <vector>

namespace depthcue::test {

struct CommandResult {
  int exitCode = -1;
  std::string out;
  std::string err;
};

// Runs DEPTHCUE_BINARY with `args` (no shell), optionally in `workingDir`, and captures both
// streams completely.
CommandResult runDepthcue(const std::vector<std::string>& args, const std::string& workingDir = {});

// Number of '\n'-terminated lines in `text` (a trailing partial line counts as one).
int lineCount(const std::string& text);

} // namespace depthcue::test
