#include "run_command.hpp"

#include "file_bytes.hpp"
#include "temp_files.hpp"

#include <catch2/catch.hpp>
#include <filesystem>

using depthcue::test::readBytes;
using depthcue::test::runDepthcue;
namespace fs = std::filesystem;

TEST_CASE("stimulus perlin prints the reference value with 17 significant digits") {
  const auto r = runDepthcue({"stimulus", "perlin", "3.14", "42", "7"});
  CHECK(r.exitCode == 0);
  CHECK(r.out == "0.13691995878400012\n");
  const auto negative = runDepthcue({"stimulus", "perlin", "-4.2", "10", "6"});
  CHECK(negative.out == "0.14208000000000043\n");
  // Beyond the range of long long: the lattice index is reduced mod 256 first (no UB), and
  // every double this large is a multiple of 256, so the point is a lattice point: 0.
  const auto huge = runDepthcue({"stimulus", "perlin", "1e30", "0", "0"});
  CHECK(huge.exitCode == 0);
  CHECK(huge.out == "0\n");
  CHECK(runDepthcue({"stimulus", "perlin", "-1e300", "0.5", "0.25"}).out ==
        runDepthcue({"stimulus", "perlin", "0", "0.5", "0.25"}).out);
}

TEST_CASE("stimulus cylinder writes the same NRRD bytes and digest twice") {
  const depthcue::test::TempDir temp;
  const fs::path& dir = temp.path();
  const std::vector<std::string> common = {"stimulus", "cylinder", "--size", "32", "--seed", "7"};
  auto a = common;
  a.insert(a.end(), {"--out", (dir / "a.nrrd").string()});
  auto b = common;
  b.insert(b.end(), {"--out", (dir / "b.nrrd").string()});
  const auto ra = runDepthcue(a);
  const auto rb = runDepthcue(b);
  REQUIRE(ra.exitCode == 0);
  REQUIRE(rb.exitCode == 0);
  CHECK_THAT(ra.out, Catch::StartsWith("digest: 165ee5afb15c8157\nrotation: "));
  CHECK(readBytes(dir / "a.nrrd") == readBytes(dir / "b.nrrd"));
  CHECK(readBytes(dir / "a.nrrd").size() > 32u * 32u * 32u);
  CHECK_THAT(readBytes(dir / "a.nrrd"), Catch::StartsWith("NRRD0004\n"));
}

TEST_CASE("stimulus cylinder writes RAW + .inf in the study's format") {
  const depthcue::test::TempDir temp;
  const fs::path& dir = temp.path();
  const auto r = runDepthcue(
      {"stimulus", "cylinder", "--size", "16", "--seed", "1", "--out", (dir / "c.raw").string()});
  REQUIRE(r.exitCode == 0);
  CHECK(readBytes(dir / "c.inf") == "16 16 16\n");
  CHECK(fs::file_size(dir / "c.raw") == 16u * 16u * 16u);
}

TEST_CASE("stimulus cylinder rejects a size outside 8..512 and a missing seed") {
  const depthcue::test::TempDir temp;
  const fs::path& dir = temp.path();
  const std::string out = (dir / "x.nrrd").string();
  auto r = runDepthcue({"stimulus", "cylinder", "--size", "600", "--seed", "1", "--out", out});
  CHECK(r.exitCode == 2);
  CHECK(r.err == "depthcue stimulus cylinder: cylinder volume: size 600 is outside 8..512\n");
  r = runDepthcue({"stimulus", "cylinder", "--size", "-4", "--seed", "1", "--out", out});
  CHECK(r.exitCode == 2);
  CHECK(r.err == "depthcue stimulus cylinder: cylinder volume: size -4 is outside 8..512\n");
  r = runDepthcue({"stimulus", "cylinder", "--out", out});
  CHECK(r.err == "depthcue stimulus: cylinder: --seed is required\n");
  r = runDepthcue({"stimulus", "cylinder", "--seed", "x1", "--out", out});
  CHECK(r.err == "depthcue stimulus: cylinder: --seed: 'x1' is not a whole number in 0..2^64-1\n");
  r = runDepthcue({"stimulus", "cylinder", "--seed", "1", "--out", (dir / "x.png").string()});
  CHECK(r.err == "depthcue stimulus: cylinder: --out '" + (dir / "x.png").string() +
                     "' must end in .nrrd or .raw\n");
  CHECK(fs::is_empty(dir));
}

TEST_CASE("stimulus rectangles prints both rectangles as JSON with the digest") {
  const std::vector<std::string> args = {
      "stimulus", "rectangles", "--base-mm", "50",     "--viewing-distance-mm",
      "536",      "--depth-mm", "30",        "--seed", "3"};
  const auto r = runDepthcue(args);
  REQUIRE(r.exitCode == 0);
  // Golden digest, changed from 809b971dcce89bb3 when the gap was put on a 1e-9 mm grid.
  CHECK_THAT(r.out, Catch::Contains("\"digest\": \"07b5f14266f09fea\""));
  CHECK_THAT(r.out, Catch::Contains("\"backWidthMm\": 52.798507462686565"));
  CHECK(runDepthcue(args).out == r.out);
  const auto negative =
      runDepthcue({"stimulus", "rectangles", "--base-mm", "-1", "--viewing-distance-mm", "536",
                   "--depth-mm", "30", "--seed", "3"});
  CHECK(negative.exitCode == 2);
  CHECK(negative.err ==
        "depthcue stimulus rectangles: rectangle pair: base size -1 mm must be > 0\n");
  const auto missing = runDepthcue({"stimulus", "rectangles", "--base-mm", "50", "--seed", "3"});
  CHECK(missing.err == "depthcue stimulus: rectangles: --viewing-distance-mm is required\n");
}

TEST_CASE("stimulus branches writes the same JSON twice and reports truth and unplaced count") {
  const depthcue::test::TempDir temp;
  const fs::path& dir = temp.path();
  const auto run = [&dir](const std::string& name) {
    return runDepthcue({"stimulus", "branches", "--branches", "20", "--lines", "1-5",
                        "--min-distance", "0.05", "--seed", "5", "--out", (dir / name).string()});
  };
  const auto a = run("a.json");
  const auto b = run("b.json");
  REQUIRE(a.exitCode == 0);
  CHECK(a.out.substr(0, a.out.rfind("wrote")) == b.out.substr(0, b.out.rfind("wrote")));
  CHECK_THAT(a.out, Catch::StartsWith("digest: fad98200ef7ddb8b\ntruth: "));
  CHECK(readBytes(dir / "a.json") == readBytes(dir / "b.json"));
  const std::string json = readBytes(dir / "a.json");
  CHECK_THAT(json, Catch::Contains("\"truthCorners\": "));
  CHECK_THAT(json, Catch::Contains("\"unplacedVertices\": 0"));
  CHECK_THAT(json, Catch::Contains("\"digest\": \"fad98200ef7ddb8b\""));
}

TEST_CASE("stimulus branches rejects impossible requests with clear messages") {
  const depthcue::test::TempDir temp;
  const fs::path& dir = temp.path();
  const std::string out = (dir / "x.json").string();
  const auto run = [&out](std::vector<std::string> extra) {
    std::vector<std::string> args = {"stimulus", "branches", "--seed", "1", "--out", out};
    args.insert(args.end(), extra.begin(), extra.end());
    return runDepthcue(args);
  };
  auto r = run({"--lines", "5-2"});
  CHECK(r.exitCode == 2);
  CHECK(r.err == "depthcue stimulus branches: branch structure: minimum lines 5 exceeds maximum "
                 "lines 2\n");
  r = run({"--lines", "3"});
  CHECK(r.err == "depthcue stimulus: branches: --lines: '3' is not LMIN-LMAX (e.g. 1-5)\n");
  r = run({"--lines", "a-b"});
  CHECK(r.err == "depthcue stimulus: branches: --lines: 'a-b' is not LMIN-LMAX (e.g. 1-5)\n");
  r = run({"--branches", "0"});
  CHECK(r.err ==
        "depthcue stimulus branches: branch structure: 0 branches requested; at least 1 is "
        "needed\n");
  r = run({"--min-distance", "5"});
  CHECK(r.err == "depthcue stimulus branches: branch structure: min distance 5 is too large: "
                 "nothing fits in the unit cube, whose diagonal is √3 ≈ 1.732\n");
  r = run({"--min-distance", "-0.5"});
  CHECK(r.err == "depthcue stimulus branches: branch structure: min distance -0.5 must be ≥ 0\n");
  CHECK(fs::is_empty(dir));
}

TEST_CASE("stimulus focus-squares prints the scene as JSON") {
  const auto r = runDepthcue({"stimulus", "focus-squares"});
  REQUIRE(r.exitCode == 0);
  CHECK_THAT(r.out, Catch::Contains("\"digest\": \"7eb963efc3e14d88\""));
  CHECK_THAT(r.out, Catch::Contains("[[-165, -15, -60], [-135, -15, -60], [-135, 15, -60], "
                                    "[-165, 15, -60]]"));
  const auto custom = runDepthcue({"stimulus", "focus-squares", "--sizes-mm", "10,20,x"});
  CHECK(custom.exitCode == 2);
  CHECK(custom.err == "depthcue stimulus: focus-squares: --sizes-mm: '10,20,x' is not three "
                      "comma-separated numbers (e.g. 1,2,3)\n");
  const auto negative = runDepthcue({"stimulus", "focus-squares", "--sizes-mm", "10,-20,30"});
  CHECK(negative.err ==
        "depthcue stimulus focus-squares: focus squares: size -20 of square 2 must be > 0\n");
}

TEST_CASE("stimulus with an unknown kind lists the known ones") {
  const auto r = runDepthcue({"stimulus", "noise"});
  CHECK(r.exitCode == 2);
  CHECK(r.err == "depthcue stimulus: unknown stimulus 'noise' (known: perlin, cylinder, "
                 "rectangles, branches, focus-squares)\n");
}
