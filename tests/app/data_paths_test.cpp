// Benchmarks and the demo find the bundled files and the shared scans when they run, not from
// a path compiled into the binary.

#include "run_command.hpp"

#include <catch2/catch.hpp>
#include <cstdlib>
#include <string>

using depthcue::test::runDepthcue;

namespace {

// Sets one environment variable for the lifetime of the object (the child inherits it).
class ScopedEnv {
public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) {
      saved_ = old;
      hadValue_ = true;
    }
    setenv(name, value, 1);
  }
  ~ScopedEnv() {
    if (hadValue_) {
      setenv(name_.c_str(), saved_.c_str(), 1);
    } else {
      unsetenv(name_.c_str());
    }
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

private:
  std::string name_;
  std::string saved_;
  bool hadValue_ = false;
};

} // namespace

TEST_CASE("the shared data folder comes from --data-dir, else DEPTHCUE_DATA_DIR") {
  {
    const ScopedEnv env("DEPTHCUE_DATA_DIR", "/nonexistent-depthcue-data");
    const auto r = runDepthcue({"bench", "volumes"});
    CHECK(r.exitCode == 1); // nothing loaded
    CHECK_THAT(r.out, Catch::Contains("skipped: /nonexistent-depthcue-data/volumes/embryo.nrrd "
                                      "not found"));
    const auto given = runDepthcue({"bench", "volumes", "--data-dir", "/elsewhere"});
    CHECK_THAT(given.out, Catch::Contains("skipped: /elsewhere/volumes/embryo.nrrd not found"));
  }
  // Without either, the scans beside the repository this binary sits in, from any folder.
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
