#include "run_command.hpp"

#include <catch2/catch.hpp>

#include <string>

using depthcue::test::runDepthcue;

TEST_CASE("bench observers rejects a bad trial count and an unknown case") {
  const auto zero = runDepthcue({"bench", "observers", "--trials", "0"});
  CHECK(zero.exitCode == 2);
  CHECK(zero.err == "depthcue bench: --trials must be between 1 and 1000\n");
  const auto unknown = runDepthcue({"bench", "observers", "--case", "cylinder/crt"});
  CHECK(unknown.exitCode == 2);
  CHECK(unknown.err ==
        "depthcue bench: --case 'cylinder/crt': unknown (known: cylinder/light-field, "
        "cylinder/stereo, cylinder/2d-orthographic, cylinder/2d-perspective, depth/light-field, "
        "depth/stereo, depth/2d-perspective)\n");
}

TEST_CASE("bench observers times a trial of the image observer beside the session's rendering",
          "[gl]") {
  const auto r = runDepthcue({"bench", "observers", "--trials", "1", "--case", "depth/stereo"});
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  CHECK_THAT(r.out, Catch::Contains("machine: "));
  CHECK_THAT(r.out, Catch::Contains("GL: "));
  CHECK_THAT(r.out, Catch::Contains("case                     display"));
  // One row: the case, its display and the frames of 4 s at the stereo monitor's 60 Hz.
  CHECK_THAT(r.out,
             Catch::Contains("depth/stereo             stereo-monitor.xml              240"));
  CHECK_THAT(r.out, Catch::Contains("/1  "));
  CHECK_THAT(r.out, !Catch::Contains("cylinder/"));
}
