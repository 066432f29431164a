// Error paths of `depthcue bench raycast` and `depthcue bench table`: one line on stderr, exit 2.
#include "run_command.hpp"

#include <catch2/catch.hpp>
#include <string>
#include <vector>

using depthcue::test::checkOneLineError;

namespace {

// `depthcue bench raycast --volume generated:8 options...`.
std::vector<std::string> raycastOfGenerated8(const std::vector<std::string>& options) {
  std::vector<std::string> args = {"bench", "raycast", "--volume", "generated:8"};
  args.insert(args.end(), options.begin(), options.end());
  return args;
}

// Each (arguments, message): the command fails with that one line.
void checkOneLineErrors(
    const std::vector<std::pair<std::vector<std::string>, std::string>>& cases) {
  for (const auto& [args, message] : cases) {
    checkOneLineError(args, message);
  }
}

const std::string kDisplays = std::string(DEPTHCUE_SOURCE_DIR) + "/protocols/displays/";

} // namespace

TEST_CASE("bench raycast rejects an unknown mode and lists the known ones") {
  checkOneLineError(raycastOfGenerated8({"--mode", "maximum"}),
                    "depthcue bench: --mode 'maximum': expected xray, mip, iso, dvr, dvr-iso or "
                    "dvr-iso-if");
}

TEST_CASE("bench raycast rejects a display that is neither desktop:WxH nor a light field") {
  checkOneLineError(raycastOfGenerated8({"--display", "desktop:12x"}),
                    "depthcue bench: --display 'desktop:12x': expected desktop:WxH");
  checkOneLineError(raycastOfGenerated8({"--display", "desktop:0x10"}),
                    "depthcue bench: --display 'desktop:0x10': expected desktop:WxH");
  const std::string stereo = kDisplays + "stereo-monitor.xml";
  checkOneLineError(raycastOfGenerated8({"--display", stereo}),
                    "depthcue bench: --display '" + stereo +
                        "': bench raycast takes a light field display file or desktop:WxH (this "
                        "file is a stereo-monitor)");
}

TEST_CASE("bench raycast names a volume file that does not exist") {
  checkOneLineErrors({
      {{"bench", "raycast", "--volume", "/nonexistent/head.nrrd"},
       "/nonexistent/head.nrrd: cannot open: No such file or directory"},
      {{"bench", "raycast", "--mode", "mip"},
       "depthcue bench: --volume FILE (or generated:N) is required"},
      {{"bench", "raycast", "--volume", "generated:4"},
       "depthcue bench: --volume 'generated:4': expected generated:N with N in [8, 1024]"},
  });
}

TEST_CASE("bench raycast rejects a frame count out of range or not a number") {
  checkOneLineErrors({
      {raycastOfGenerated8({"--frames", "0"}), "depthcue bench: --frames 0: expected 1 to 1000"},
      {raycastOfGenerated8({"--frames", "1001"}),
       "depthcue bench: --frames 1001: expected 1 to 1000"},
      {raycastOfGenerated8({"--frames", "abc"}),
       "depthcue bench: --frames: 'abc' is not a whole number"},
  });
}

TEST_CASE("bench table rejects a bad frame count and a missing volume file") {
  checkOneLineErrors({
      {{"bench", "table", "--frames", "0"}, "depthcue bench: --frames 0: expected 1 to 100"},
      {{"bench", "table", "--frames", "101"}, "depthcue bench: --frames 101: expected 1 to 100"},
      {{"bench", "table", "--volume", "/nonexistent/head.nrrd"},
       "depthcue bench: --volume '/nonexistent/head.nrrd': no such file (run from "
       "the repository root, or give --volume FILE or generated:256)"},
  });
}

TEST_CASE("bench display rejects a frame count out of range, even one that overflows an int") {
  const std::string outOfRange = "depthcue bench: --frames must be between 1 and 1000";
  checkOneLineErrors({
      {{"bench", "display", "--frames", "0"}, outOfRange},
      {{"bench", "display", "--frames", "1001"}, outOfRange},
      // 2^32 + 5 would be 5 after a cast to int: checked before any narrowing.
      {{"bench", "display", "--frames", "4294967301"}, outOfRange},
  });
}
