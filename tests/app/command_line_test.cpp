#include "run_command.hpp"

#include <catch2/catch.hpp>

using depthcue::test::lineCount;
using depthcue::test::runDepthcue;

TEST_CASE("depthcue --version prints the version and the git SHA") {
  const auto result = runDepthcue({"--version"});
  CHECK(result.exitCode == 0);
  CHECK_THAT(result.out,
             Catch::Matches(R"(depthcue \d+\.\d+\.\d+ \(([0-9a-f]{12}(-dirty)?|unknown)\)\n)"));
}

TEST_CASE("depthcue --help lists every subcommand") {
  const auto result = runDepthcue({"--help"});
  CHECK(result.exitCode == 0);
  CHECK_THAT(result.out, Catch::Contains("usage: depthcue <command>"));
  CHECK_THAT(result.out, Catch::Contains("  bench"));
}

TEST_CASE("an unknown subcommand prints one line and exits 2") {
  const auto result = runDepthcue({"frobnicate"});
  CHECK(result.exitCode == 2);
  CHECK(result.err == "depthcue: unknown command 'frobnicate' (see 'depthcue --help')\n");
  CHECK(lineCount(result.err) == 1);
}

TEST_CASE("an unknown top-level option prints one line and exits 2") {
  const auto result = runDepthcue({"--frobnicate"});
  CHECK(result.exitCode == 2);
  CHECK(result.err == "depthcue: unknown option '--frobnicate' (see 'depthcue --help')\n");
}

TEST_CASE("an unknown option of a subcommand prints one line and exits 2") {
  const auto result = runDepthcue({"bench", "--list", "--frobnicate"});
  CHECK(result.exitCode == 2);
  CHECK(result.err ==
        "depthcue bench: unknown option '--frobnicate' (see 'depthcue bench --help')\n");
}

TEST_CASE("no arguments prints the help to stderr and exits 2") {
  const auto result = runDepthcue({});
  CHECK(result.exitCode == 2);
  CHECK_THAT(result.err, Catch::Contains("usage: depthcue <command>"));
}
