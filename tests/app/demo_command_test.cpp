#include "run_command.hpp"
#include "temp_files.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

using depthcue::test::runDepthcue;
namespace fs = std::filesystem;

TEST_CASE("demo runs the bundled protocol on both displays and prints the ANOVA", "[gl]") {
  const depthcue::test::TempDir dir("demo");
  const fs::path out = dir.path() / "out";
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
  CHECK(r.out.find("Binomial GLMM (logit link, adaptive Gauss-Hermite quadrature, 10 points): "
                   "correct ~ display_kind + (1 | subject)") != std::string::npos);
}

TEST_CASE("demo reports its usage errors in one line") {
  const auto zero = runDepthcue({"demo", "--subjects", "0"});
  CHECK(zero.exitCode == 2);
  CHECK(zero.err == "depthcue demo: --subjects 0: must be between 1 and 99\n");
  const depthcue::test::TempDir dir("demo-none");
  const auto missing = runDepthcue(
      {"demo", "--protocol", "/nonexistent/demo.xml", "--out", (dir.path() / "out").string()});
  CHECK(missing.exitCode == 2);
  CHECK(missing.err == "/nonexistent/demo.xml: cannot open: No such file or directory\n");
}
