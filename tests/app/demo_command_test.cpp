#include "run_command.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <string>
#include <unistd.h>

using depthcue::test::runDepthcue;
namespace fs = std::filesystem;

TEST_CASE("demo runs the bundled protocol on both displays and prints the ANOVA", "[gl]") {
  const fs::path out = fs::temp_directory_path() / ("depthcue-demo-" + std::to_string(::getpid()));
  fs::remove_all(out);
  const auto r = runDepthcue({"demo", "--subjects", "2", "--out", out.string()});
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  for (const char* file :
       {"light-field/demo_S01.csv", "light-field/demo_S02.csv", "monitor-2d/demo_S01.csv",
        "monitor-2d/demo_S02.csv", "light-field/demo_S01.json", "sessions_summary.csv"}) {
    INFO(file);
    CHECK(fs::exists(out / file));
  }
  CHECK(r.out.find("4 sessions in ") != std::string::npos);
  CHECK(r.out.find("per condition (main trials, all subjects):") != std::string::npos);
  CHECK(r.out.find("Analysis of variance: proportion_correct ~ display_kind") != std::string::npos);
  CHECK(r.out.find("psychometric fit (gauss): correct ~ stimulus_level") != std::string::npos);
  fs::remove_all(out);
}

TEST_CASE("demo reports its usage errors in one line") {
  const auto zero = runDepthcue({"demo", "--subjects", "0"});
  CHECK(zero.exitCode == 2);
  CHECK(zero.err == "depthcue demo: --subjects 0: must be between 1 and 99\n");
  const auto missing = runDepthcue({"demo", "--protocol", "/nonexistent/demo.xml", "--out",
                                    (fs::temp_directory_path() / "depthcue-demo-none").string()});
  CHECK(missing.exitCode == 2);
  CHECK(missing.err == "/nonexistent/demo.xml: cannot open: No such file or directory\n");
}
