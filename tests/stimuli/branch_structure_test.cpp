#include "depthcue/core/error.hpp"
#include "depthcue/stimuli/branch_structure.hpp"
#include "depthcue/stimuli/digest.hpp"
#include "depthcue/stimuli/segment_distance.hpp"

#include <catch2/catch.hpp>

using namespace depthcue::stimuli;

namespace {

struct Line {
  std::size_t branch;
  std::size_t index; // within the branch
  glm::dvec3 a, b;
};

std::vector<Line> linesOf(const BranchStructure& s) {
  std::vector<Line> lines;
  for (std::size_t b = 0; b < s.branches.size(); ++b) {
    const auto& v = s.branches[b].vertices;
    for (std::size_t i = 1; i < v.size(); ++i) {
      lines.push_back({b, i - 1, s.vertices[v[i - 1]], s.vertices[v[i]]});
    }
  }
  return lines;
}

// `branches` branches of minLines to maxLines lines each, at least minDistance apart.
BranchParams crowding(std::uint64_t seed, int branches, int minLines, int maxLines,
                      double minDistance) {
  return BranchParams{.branches = branches,
                      .minLines = minLines,
                      .maxLines = maxLines,
                      .minDistance = minDistance,
                      .seed = seed};
}

} // namespace

TEST_CASE("no two non-adjacent lines of a branch structure are closer than r") {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    BranchParams params;
    params.seed = seed;
    params.minDistance = 0.08;
    const BranchStructure s = generateBranches(params);
    const auto lines = linesOf(s);
    for (std::size_t i = 0; i < lines.size(); ++i) {
      for (std::size_t j = i + 1; j < lines.size(); ++j) {
        const bool adjacent =
            lines[i].branch == lines[j].branch &&
            (lines[i].index + 1 == lines[j].index || lines[j].index + 1 == lines[i].index);
        if (adjacent) {
          continue;
        }
        REQUIRE(segmentDistance(lines[i].a, lines[i].b, lines[j].a, lines[j].b) >= 0.08);
      }
    }
    // Every branch's first vertex keeps r from every other branch's lines and first vertex.
    for (std::size_t b = 0; b < s.branches.size(); ++b) {
      if (s.branches[b].vertices.empty()) {
        continue;
      }
      const glm::dvec3 first = s.vertices[s.branches[b].vertices.front()];
      for (const Line& l : lines) {
        if (l.branch != b) {
          REQUIRE(pointSegmentDistance(first, l.a, l.b) >= 0.08);
        }
      }
    }
  }
}

TEST_CASE("branches have their drawn number of lines inside the unit cube") {
  const BranchStructure s = generateBranches(crowding(11, 12, 2, 4, 0.02));
  REQUIRE(s.branches.size() == 12);
  int requestedVertices = 0;
  std::size_t placed = 0;
  for (const Branch& b : s.branches) {
    CHECK(b.requestedLines >= 2);
    CHECK(b.requestedLines <= 4);
    CHECK(b.lines() <= b.requestedLines);
    requestedVertices += b.requestedLines + 1;
    placed += b.vertices.size();
  }
  // Unplaced vertices account exactly for the shortfall.
  CHECK(placed == s.vertices.size());
  CHECK(static_cast<int>(placed) + s.unplacedVertices == requestedVertices);
  CHECK(s.unplacedVertices == 0); // r = 0.02 leaves plenty of room
  for (const glm::dvec3& v : s.vertices) {
    CHECK(v.x >= 0.0);
    CHECK(v.x < 1.0);
    CHECK(v.y >= 0.0);
    CHECK(v.y < 1.0);
    CHECK(v.z >= 0.0);
    CHECK(v.z < 1.0);
  }
  // Truth: every vertex of the target branch, first and last included.
  CHECK(s.truthCorners == static_cast<int>(s.branches[s.targetBranch].vertices.size()));
  CHECK(s.truthCorners == s.branches[s.targetBranch].lines() + 1);
}

TEST_CASE("a crowded structure reports the vertices it could not place") {
  BranchParams params = crowding(3, 40, 5, 5, 0.08);
  params.maxAttemptsPerVertex = 20;
  const BranchStructure s = generateBranches(params);
  CHECK(s.unplacedVertices > 0);
  CHECK(static_cast<int>(s.vertices.size()) + s.unplacedVertices == 40 * 6);
}

TEST_CASE("the branch scene has a box per vertex and marks the target's first vertex") {
  BranchParams params;
  params.seed = 5;
  const BranchStructure s = generateBranches(params);
  BranchPlacement placement;
  placement.cubeEdgeMm = 100.0;
  placement.centreMm = {0.0, 0.0, -20.0};
  const Scene scene = branchScene(s, placement);
  CHECK(scene.kind == "branches");
  CHECK(scene.boxes.size() == s.vertices.size());
  REQUIRE(scene.markers.size() == 1);
  const glm::dvec3 start = s.vertices[s.branches[s.targetBranch].vertices.front()];
  const glm::dvec3 expectedMm = glm::dvec3(0, 0, -20) + (start - 0.5) * 100.0;
  CHECK(scene.markers[0].positionMm.x == Approx(expectedMm.x));
  CHECK(scene.markers[0].positionMm.z == Approx(expectedMm.z));
  CHECK(scene.markers[0].label == "target-start");
  int red = 0;
  for (const Box& b : scene.boxes) {
    red += b.colour == glm::vec4(1, 0, 0, 1) ? 1 : 0;
  }
  CHECK(red == 1);
  CHECK(digestHex(sceneDigest(scene)) == "0615fe2abbbddd47");
  CHECK(sceneDigest(branchScene(generateBranches(params), placement)) == sceneDigest(scene));
}

TEST_CASE("impossible branch requests give clear errors") {
  BranchParams p;
  p.branches = 0;
  CHECK_THROWS_WITH(generateBranches(p),
                    "branch structure: 0 branches requested; at least 1 is needed");
  p = BranchParams{};
  p.minLines = 5;
  p.maxLines = 2;
  CHECK_THROWS_WITH(generateBranches(p),
                    "branch structure: minimum lines 5 exceeds maximum lines 2");
  p = BranchParams{};
  p.minDistance = -0.1;
  CHECK_THROWS_WITH(generateBranches(p), "branch structure: min distance -0.1 must be ≥ 0");
  p = BranchParams{};
  p.minDistance = 2.0;
  CHECK_THROWS_WITH(generateBranches(p),
                    "branch structure: min distance 2 is too large: nothing fits in the unit "
                    "cube, whose diagonal is √3 ≈ 1.732");
  p = BranchParams{};
  p.minDistance = 1.2;
  p.seed = 1;
  CHECK_THROWS_AS(generateBranches(p), depthcue::DomainError);
  CHECK_THROWS_WITH(generateBranches(p), Catch::Contains("leaves no room for the target branch"));
}

TEST_CASE("a large min distance succeeds exactly when the seed makes branch 1 the target") {
  // The documented rule: branch 1's first line always fits; a later target fits no line when
  // r = 1.7 leaves no room beside branch 1. Both outcomes occur among a few seeds.
  int succeeded = 0;
  int refused = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    BranchParams p;
    p.branches = 4;
    p.minDistance = 1.7;
    p.seed = seed;
    try {
      const BranchStructure s = generateBranches(p);
      CHECK(s.targetBranch == 0);
      CHECK(s.branches[0].lines() >= 1);
      CHECK(s.unplacedVertices > 0);
      ++succeeded;
    } catch (const depthcue::DomainError& e) {
      const std::string message = e.what();
      CHECK_THAT(message, Catch::StartsWith("branch structure: min distance 1.7 leaves no room "
                                            "for the target branch (branch "));
      CHECK_FALSE(message.starts_with("branch structure: min distance 1.7 leaves no room for the "
                                      "target branch (branch 1 "));
      ++refused;
    }
  }
  CHECK(succeeded > 0);
  CHECK(refused > 0);
}
