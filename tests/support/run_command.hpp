#pragma once

// Runs the real `depthcue` binary as a child process for end-to-end tests of the command line.

#include "child_process.hpp"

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

// Runs `depthcue args`, which must succeed: REQUIREs exit code 0 (showing stderr where not).
CommandResult runDepthcueOk(const std::vector<std::string>& args,
                            const std::string& workingDir = {});

// Runs `depthcue args` and checks that it fails as every usage and input error does: exit
// code 2 and exactly `message` and a newline on stderr. Returns the result for more checks.
CommandResult checkOneLineError(const std::vector<std::string>& args, const std::string& message);

struct BoundedCommandResult : CommandResult {
  bool timedOut = false;    // killed when limits.wallTime passed
  long peakResidentKiB = 0; // the child's largest resident set
};

// Runs `depthcue args` as runDepthcue does, under `limits`: killed after limits.wallTime, and
// its address space at most limits.addressSpaceGrowthBytes more than the test process's (the
// binary is exec'd in a child that inherits the limit, as `prlimit --as` would set it).
BoundedCommandResult runDepthcueBounded(const std::vector<std::string>& args, ChildLimits limits);

// In a child process: replaces it with DEPTHCUE_BINARY run with `args`; exits 127 where that
// fails. DEPTHCUE_TEST_BINARY in the environment names another binary to run instead, so the
// command-line tests can show what an earlier build of depthcue did with the same inputs. For tests
// that handle the child's streams themselves.
[[noreturn]] void execDepthcue(const std::vector<std::string>& args);

// Number of '\n'-terminated lines in `text` (a trailing partial line counts as one).
int lineCount(const std::string& text);

} // namespace depthcue::test
