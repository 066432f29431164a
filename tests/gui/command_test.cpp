// The commands that open windows, run as a user runs them: the real binary on the X display.

#include "run_command.hpp"

#include <catch2/catch.hpp>

using depthcue::test::runDepthcue;

TEST_CASE("depthcue screens lists the X display's screen with its geometry", "[gui]") {
  const auto result = runDepthcue({"screens"});
  CHECK(result.exitCode == 0);
  CHECK_THAT(result.out, Catch::StartsWith("index  name  geometry  device pixel ratio"));
  CHECK_THAT(result.out, Catch::Contains("0  screen  1280x1024 at 0,0  device pixel ratio 1"));
  CHECK_THAT(result.out, Catch::Contains("(primary)"));
}

TEST_CASE("a subject window on a screen that does not exist is refused with the screens there "
          "are",
          "[gui]") {
  const auto result =
      runDepthcue({"run", std::string(DEPTHCUE_SOURCE_DIR) + "/protocols/experiments/demo.xml",
                   "--subject", "S1", "--observer", "human", "--screen", "7"});
  CHECK(result.exitCode == 2);
  // The last line: Qt may warn first (an unset XDG_RUNTIME_DIR outside the test command).
  CHECK_THAT(
      result.err,
      Catch::EndsWith("\ndepthcue run: --screen 7: no such screen (screens: 0 (screen))\n") ||
          Catch::Equals("depthcue run: --screen 7: no such screen (screens: 0 (screen))\n"));
}

TEST_CASE("bench presentation checks its duration before opening a window", "[gui]") {
  const auto result = runDepthcue({"bench", "presentation", "--seconds", "0"});
  CHECK(result.exitCode == 2);
  CHECK(result.err == "depthcue bench: --seconds must be above 0 and at most 600\n");
}
