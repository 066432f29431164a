// The command-line face of the subject window: flags, and the errors a user can reach before
// (or instead of) a window opening.

#include "run_command.hpp"
#include "scoped_env.hpp"
#include "temp_files.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <optional>
#include <string>

using depthcue::test::runDepthcue;
using depthcue::test::ScopedEnv;

namespace {

const std::string kDemo = std::string(DEPTHCUE_SOURCE_DIR) + "/protocols/experiments/demo.xml";
const std::string kFocus =
    std::string(DEPTHCUE_SOURCE_DIR) + "/protocols/experiments/focus_squares.xml";

// Unsets the display variables for the lifetime of the object (the child inherits that).
struct NoDisplay {
  ScopedEnv display{"DISPLAY", std::nullopt};
  ScopedEnv wayland{"WAYLAND_DISPLAY", std::nullopt};
  ScopedEnv platform{"QT_QPA_PLATFORM", std::nullopt};
};

// Every case fails as a usage error does: exit 2, one line on stderr.
void check(const std::vector<std::string>& args, const std::string& message) {
  depthcue::test::checkOneLineError(args, message);
}

} // namespace

TEST_CASE("a human session without a display says how to get one, and writes nothing",
          "[needs-gui]") {
  const NoDisplay none;
  const depthcue::test::TempDir out("human-no-display");
  check({"run", kDemo, "--subject", "S1", "--observer", "human", "--out", out.path().string()},
        "depthcue run: no display to open windows on (neither DISPLAY nor WAYLAND_DISPLAY is "
        "set); run it in a desktop session, or under xvfb-run for a virtual screen");
  check({"console"}, "depthcue console: no display to open windows on (neither DISPLAY nor "
                     "WAYLAND_DISPLAY is set); run it in a desktop session, or under xvfb-run "
                     "for a virtual screen");
  check({"screens"}, "depthcue screens: no display to open windows on (neither DISPLAY nor "
                     "WAYLAND_DISPLAY is set); run it in a desktop session, or under xvfb-run "
                     "for a virtual screen");
  // Refused before the session opened its results file.
  CHECK(std::filesystem::is_empty(out.path()));
}

TEST_CASE("subject-window flags are checked before anything opens", "[needs-gui]") {
  check({"run", kDemo, "--subject", "S1", "--observer", "human", "--light-field-view", "eye"},
        "depthcue run: --light-field-view 'eye': not one of: framelets, pilot");
  check({"run", kDemo, "--subject", "S1", "--observer", "human", "--eye", "0,0,900"},
        "depthcue run: --eye places the pilot view's simulated eye: give --light-field-view "
        "pilot");
  check({"run", kDemo, "--subject", "S1", "--observer", "human", "--light-field-view", "pilot",
         "--eye", "0,900"},
        "depthcue run: --eye: '0,900' is not X,Y,Z (numbers in mm)");
  check({"run", kFocus, "--subject", "S1", "--observer", "human", "--focus-settings", "1,2"},
        "depthcue run: --focus-settings: with --observer human the experimenter types each "
        "setting in the subject window");
  check({"console", kDemo, kFocus}, "depthcue console: takes at most one PROTOCOL.xml");
}

TEST_CASE("a build without the GUI says so for every feature that needs it", "[no-gui]") {
  check({"run", kDemo, "--subject", "S1", "--observer", "human"},
        "depthcue run: --observer human needs the GUI, and this depthcue was built without it "
        "(DEPTHCUE_BUILD_GUI=OFF)");
  check({"display", "analytics",
         std::string(DEPTHCUE_SOURCE_DIR) + "/protocols/displays/holovizio-96.xml", "--plot",
         "plots"},
        "depthcue display: --plot needs the GUI, and this depthcue was built without it "
        "(DEPTHCUE_BUILD_GUI=OFF)");
  check({"console"}, "depthcue: unknown command 'console' (see 'depthcue --help')");
}
