#include "run_command.hpp"

#include "depthcue/core/random.hpp"
#include "protocol_xml.hpp"
#include "temp_files.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fmt/format.h>
#include <string>
#include <utility>
#include <vector>

using depthcue::test::runDepthcue;

namespace {

const std::string kExperiments = std::string(DEPTHCUE_SOURCE_DIR) + "/protocols/experiments/";
const std::string kDisplays = std::string(DEPTHCUE_SOURCE_DIR) + "/protocols/displays/";

// Two sequential trials of `controller` with `parameters` on the bundled 2D monitor; no model
// observer.
depthcue::test::ProtocolXml
validateXml(const std::string& controller,
            const std::vector<std::pair<std::string, std::string>>& parameters = {}) {
  return depthcue::test::ProtocolXml{}
      .experiment(controller, parameters)
      .display(kDisplays + "monitor-2d.xml")
      .drop("conditions")
      .design("2", "sequential")
      .set("exposure", "durationMs", "100")
      .set("seed", "value", "9")
      .modelObservers({});
}

} // namespace

TEST_CASE("validate accepts every bundled protocol") {
  for (const char* name : {"rotating_cylinder.xml", "focus_squares.xml", "depth_discrimination.xml",
                           "depth_discrimination_staircase.xml", "depth_discrimination_fine.xml",
                           "branch_counting.xml", "demo.xml"}) {
    INFO(name);
    const auto r = runDepthcue({"validate", kExperiments + name});
    CHECK(r.err == "");
    CHECK(r.exitCode == 0);
    CHECK_THAT(r.out, Catch::EndsWith("protocol is valid\n"));
  }
}

TEST_CASE("validate lists the trials of a subject with seeds, blocks and frames") {
  const auto r =
      runDepthcue({"validate", kExperiments + "rotating_cylinder.xml", "--subject", "S02"});
  REQUIRE(r.exitCode == 0);
  // Subject 2 runs Williams row 1 of 2 conditions: mip first, then xray.
  CHECK_THAT(r.out, Catch::Contains("latin-square row 1"));
  CHECK_THAT(r.out, Catch::Contains("trials: 42 in 2 block(s)\n"));
  // 1000 ms at the light field's 12.5 3D frames per second: 12.5 frames, rounded to 13.
  CHECK_THAT(r.out, Catch::Contains("exposure: 1000 ms = 13 frame(s) at 12.5 Hz (1040 ms shown), "
                                    "then black\n"));
  // Trial 2 is the first main trial; its seed from the documented derivation, written out.
  const std::uint64_t session = depthcue::mix64(20060501ULL ^ depthcue::mix64(2));
  const std::uint64_t seed2 =
      depthcue::mix64(depthcue::mix64(session) ^ (2 * 0xD1B54A32D192ED03ULL));
  CHECK_THAT(r.out, Catch::Contains(fmt::format("{:>5}  {:>5}  {:<8}  {:>20}  {:>6}  {}\n", 2, 1,
                                                "no", seed2, 13, "rendering=mip")));
  CHECK_THAT(r.out, Catch::Contains(fmt::format("{:>5}  {:>5}  {:<8}  ", 0, 0, "yes")));
  CHECK_THAT(r.out, Catch::Contains("rendering=xray  (break before)\n"));
}

TEST_CASE("validate estimates the session's length from exposures and answer times") {
  // demo.xml on the light field: 24 trials of 80 ms (one 3D frame at 12.5 Hz) plus the
  // light-field model observer's median answer of 1500 ms: 37.92 s.
  const auto r = runDepthcue({"validate", kExperiments + "demo.xml"});
  REQUIRE(r.exitCode == 0);
  CHECK_THAT(r.out, Catch::Contains("expected duration: about 0.6 min (exposures and "
                                    "model-observer answer times; breaks and screens not "
                                    "counted)\n"));
}

TEST_CASE("validate reports a protocol error with its location and exit code 2") {
  const depthcue::test::TempDir dir("validate-bad");
  const std::string path =
      validateXml("depth-discrimination")
          .put(depthcue::test::verbatimElement("seed", R"(<seed value="9"/><seed value="1"/>)"))
          .writeTo(dir.path() / "depthcue_validate_bad.xml")
          .string();
  const auto r = runDepthcue({"validate", path});
  CHECK(r.exitCode == 2);
  CHECK(r.err ==
        path + ":7:20: element <seed>: appears more than once inside <depthcue-protocol>\n");
}

TEST_CASE("validate checks the experiment parameters through the named controller") {
  const depthcue::test::TempDir dir("validate-controller");
  const std::string unknown =
      validateXml("lines").writeTo(dir.path() / "depthcue_validate_controller.xml").string();
  const auto r = runDepthcue({"validate", unknown});
  CHECK(r.exitCode == 2);
  // Located at <experiment> (line 2, column 3 of the file validateXml writes).
  CHECK(r.err == unknown + ":2:3: unknown experiment controller 'lines' (known: rotating-cylinder, "
                           "focus-squares, depth-discrimination, branch-counting)\n");
  const std::string missing = validateXml("depth-discrimination", {{"baseSizeMm", "-4"}})
                                  .writeTo(dir.path() / "depthcue_validate_parameter.xml")
                                  .string();
  const auto m = runDepthcue({"validate", missing});
  CHECK(m.exitCode == 2);
  CHECK_THAT(m.err, Catch::StartsWith(missing + ":3:5: parameter 'baseSizeMm': "));
}

TEST_CASE("validate needs a subject id with a number") {
  const auto r = runDepthcue({"validate", kExperiments + "demo.xml", "--subject", "anna"});
  CHECK(r.exitCode == 2);
  CHECK(r.err == "subject id 'anna' has no number (needed for counterbalancing and seeding)\n");
}
