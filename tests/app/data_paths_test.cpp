// Benchmarks and the demo find the bundled files and the shared scans when they run, not from
// a path compiled into the binary.

#include "run_command.hpp"
#include "scoped_env.hpp"

#include <catch2/catch.hpp>
#include <string>

using depthcue::test::runDepthcue;

using depthcue::test::ScopedEnv;

TEST_CASE("the shared data folder comes from --data-dir, else DEPTHCUE_DATA_DIR") {
  {
    const ScopedEnv env("DEPTHCUE_DATA_DIR", "/nonexistent-depthcue-data");
    const auto r = runDepthcue({"bench", "volumes"});
    CHECK(r.exitCode == 1); // nothing loaded
    CHECK_THAT(r.out, Catch::Contains("skipped: /nonexistent-depthcue-data/volumes/embryo.nrrd "
                                      "not found"));
    const auto given = runDepthcue({"bench", "volumes", "--data-dir", "/elsewhere"});
    CHECK(given.exitCode == 1);
    CHECK_THAT(given.out, Catch::Contains("skipped: /elsewhere/volumes/embryo.nrrd not found"));
  }
  // Without either, the scans beside the repository this binary sits in, from any folder.
  const ScopedEnv noEnv("DEPTHCUE_DATA_DIR", std::nullopt);
  const auto found = runDepthcue({"bench", "volumes"}, "/");
  INFO(found.out);
  CHECK(found.exitCode == 0);
  CHECK_THAT(found.out, Catch::Contains("embryo.nrrd"));
  CHECK_THAT(found.out, !Catch::Contains("skipped"));
}

TEST_CASE("the bundled display files are found from any working folder", "[gl]") {
  const auto r = runDepthcue({"bench", "display", "--frames", "1"}, "/");
  INFO(r.err);
  CHECK(r.exitCode == 0);
  CHECK_THAT(r.out, Catch::Contains("median"));
}
