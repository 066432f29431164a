// Error paths of `depthcue bench raycast` and `depthcue bench table`: one line on stderr, exit 2.
#include "run_command.hpp"

#include <catch2/catch.hpp>
#include <string>
#include <vector>

using depthcue::test::runDepthcue;

namespace {

// Runs the command and checks it fails with exactly `message` (plus its newline) on stderr.
void requireUsageError(const std::vector<std::string>& args, const std::string& message) {
  const auto r = runDepthcue(args);
  INFO("stderr: " << r.err);
  CHECK(r.exitCode == 2);
  CHECK(r.err == message + "\n");
}

const std::string kDisplays = std::string(DEPTHCUE_SOURCE_DIR) + "/protocols/displays/";

} // namespace

TEST_CASE("bench raycast rejects an unknown mode and lists the known ones") {
  requireUsageError({"bench", "raycast", "--volume", "generated:8", "--mode", "maximum"},
                    "depthcue bench: --mode 'maximum': expected xray, mip, iso, dvr, dvr-iso or "
                    "dvr-iso-if");
}

TEST_CASE("bench raycast rejects a display that is neither desktop:WxH nor a light field") {
  requireUsageError({"bench", "raycast", "--volume", "generated:8", "--display", "desktop:12x"},
                    "depthcue bench: --display 'desktop:12x': expected desktop:WxH");
  requireUsageError({"bench", "raycast", "--volume", "generated:8", "--display", "desktop:0x10"},
                    "depthcue bench: --display 'desktop:0x10': expected desktop:WxH");
  const std::string stereo = kDisplays + "stereo-monitor.xml";
  requireUsageError({"bench", "raycast", "--volume", "generated:8", "--display", stereo},
                    "depthcue bench: --display '" + stereo +
                        "': bench raycast takes a light field display file or desktop:WxH (this "
                        "file is a stereo-monitor)");
}

TEST_CASE("bench raycast names a volume file that does not exist") {
  requireUsageError({"bench", "raycast", "--volume", "/nonexistent/head.nrrd"},
                    "/nonexistent/head.nrrd: cannot open: No such file or directory");
  requireUsageError({"bench", "raycast", "--mode", "mip"},
                    "depthcue bench: --volume FILE (or generated:N) is required");
  requireUsageError({"bench", "raycast", "--volume", "generated:4"},
                    "depthcue bench: --volume 'generated:4': expected generated:N with N in [8, "
                    "1024]");
}

TEST_CASE("bench raycast rejects a frame count out of range or not a number") {
  requireUsageError({"bench", "raycast", "--volume", "generated:8", "--frames", "0"},
                    "depthcue bench: --frames 0: expected 1 to 1000");
  requireUsageError({"bench", "raycast", "--volume", "generated:8", "--frames", "1001"},
                    "depthcue bench: --frames 1001: expected 1 to 1000");
  requireUsageError({"bench", "raycast", "--volume", "generated:8", "--frames", "abc"},
                    "depthcue bench: --frames: 'abc' is not a whole number");
}

TEST_CASE("bench table rejects a bad frame count and a missing volume file") {
  requireUsageError({"bench", "table", "--frames", "0"},
                    "depthcue bench: --frames 0: expected 1 to 100");
  requireUsageError({"bench", "table", "--frames", "101"},
                    "depthcue bench: --frames 101: expected 1 to 100");
  requireUsageError({"bench", "table", "--volume", "/nonexistent/head.nrrd"},
                    "depthcue bench: --volume '/nonexistent/head.nrrd': no such file (run from "
                    "the repository root, or give --volume FILE or generated:256)");
}

TEST_CASE("bench display rejects a frame count out of range, even one that overflows an int") {
  requireUsageError({"bench", "display", "--frames", "0"},
                    "depthcue bench: --frames must be between 1 and 1000");
  requireUsageError({"bench", "display", "--frames", "1001"},
                    "depthcue bench: --frames must be between 1 and 1000");
  // 2^32 + 5 would be 5 after a cast to int: checked before any narrowing.
  requireUsageError({"bench", "display", "--frames", "4294967301"},
                    "depthcue bench: --frames must be between 1 and 1000");
}
