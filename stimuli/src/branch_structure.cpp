#include "depthcue/stimuli/branch_structure.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/core/random.hpp"
#include "depthcue/stimuli/segment_distance.hpp"

#include <cmath>
#include <fmt/format.h>
#include <optional>

namespace depthcue::stimuli {

namespace {

// An obstacle: a line of some branch, or a branch's first vertex (a zero-length segment).
struct Obstacle {
  glm::dvec3 a;
  glm::dvec3 b;
  std::size_t branch;
  int line; // index of the line within its branch; −1 for a first vertex
};

glm::dvec3 randomPoint(Random& rng) {
  const double x = rng.uniform();
  const double y = rng.uniform();
  const double z = rng.uniform();
  return {x, y, z};
}

// The first of up to `attempts` random points that is clear (more than the minimum distance
// from) every obstacle `blocks` does not exempt; nullopt when every attempt was blocked.
template <typename Blocks>
std::optional<glm::dvec3> placeVertex(Random& rng, int attempts,
                                      const std::vector<Obstacle>& obstacles, Blocks&& blocks) {
  for (int attempt = 0; attempt < attempts; ++attempt) {
    const glm::dvec3 v = randomPoint(rng);
    bool clear = true;
    for (const Obstacle& o : obstacles) {
      if (blocks(v, o)) {
        clear = false;
        break;
      }
    }
    if (clear) {
      return v;
    }
  }
  return std::nullopt;
}

} // namespace

BranchStructure generateBranches(const BranchParams& params) {
  const auto fail = [](const std::string& what) {
    throw InputError(fmt::format("branch structure: {}", what));
  };
  if (params.branches < 1) {
    fail(fmt::format("{} branches requested; at least 1 is needed", params.branches));
  }
  if (params.minLines < 1) {
    fail(fmt::format("minimum of {} lines per branch; at least 1 is needed", params.minLines));
  }
  if (params.minLines > params.maxLines) {
    fail(
        fmt::format("minimum lines {} exceeds maximum lines {}", params.minLines, params.maxLines));
  }
  if (!(params.minDistance >= 0.0) || !std::isfinite(params.minDistance)) {
    fail(fmt::format("min distance {} must be ≥ 0", params.minDistance));
  }
  // No two points of the unit cube are more than √3 apart: with r ≥ √3 nothing but the first
  // vertex could ever be placed. (r·r ≥ 3 avoids rounding in √3.)
  if (params.minDistance * params.minDistance >= 3.0) {
    fail(fmt::format("min distance {} is too large: nothing fits in the unit cube, whose "
                     "diagonal is √3 ≈ 1.732",
                     params.minDistance));
  }
  if (params.maxAttemptsPerVertex < 1) {
    fail(fmt::format("{} attempts per vertex; at least 1 is needed", params.maxAttemptsPerVertex));
  }

  const double r = params.minDistance;
  Random rng(deriveStreamSeed(params.seed, kBranchStream));
  BranchStructure result;
  result.targetBranch =
      static_cast<std::size_t>(rng.below(static_cast<std::uint64_t>(params.branches)));
  std::vector<Obstacle> obstacles;

  for (int b = 0; b < params.branches; ++b) {
    const auto branchIndex = static_cast<std::size_t>(b);
    Branch branch;
    branch.requestedLines = static_cast<int>(rng.integer(params.minLines, params.maxLines));
    const int wanted = branch.requestedLines + 1;

    // First vertex: clear of every line and first vertex placed so far.
    const std::optional<glm::dvec3> first = placeVertex(
        rng, params.maxAttemptsPerVertex, obstacles, [&](const glm::dvec3& v, const Obstacle& o) {
          return segmentDistance(v, v, o.a, o.b) < r;
        });
    if (!first) {
      result.unplacedVertices += wanted;
      result.branches.push_back(std::move(branch));
      continue;
    }
    branch.vertices.push_back(result.vertices.size());
    result.vertices.push_back(*first);
    obstacles.push_back({*first, *first, branchIndex, -1});

    for (int line = 0; line < branch.requestedLines; ++line) {
      const glm::dvec3 u = result.vertices[branch.vertices.back()];
      const std::optional<glm::dvec3> next = placeVertex(
          rng, params.maxAttemptsPerVertex, obstacles, [&](const glm::dvec3& v, const Obstacle& o) {
            // The line shares u with its predecessor (or with the branch's first vertex): that
            // line only blocks v where the new line would fold back onto it.
            if (o.branch == branchIndex && o.line == line - 1) {
              return o.line >= 0 && pointSegmentDistance(v, o.a, o.b) < r;
            }
            return segmentDistance(u, v, o.a, o.b) < r;
          });
      if (!next) {
        result.unplacedVertices += wanted - static_cast<int>(branch.vertices.size());
        break;
      }
      branch.vertices.push_back(result.vertices.size());
      result.vertices.push_back(*next);
      obstacles.push_back({u, *next, branchIndex, line});
    }
    result.branches.push_back(std::move(branch));
  }

  const Branch& target = result.branches[result.targetBranch];
  if (target.lines() < 1) {
    throw DomainError(fmt::format(
        "branch structure: min distance {} leaves no room for the target branch (branch {} "
        "has no line; {} vertices unplaced); use a smaller min distance",
        r, result.targetBranch + 1, result.unplacedVertices));
  }
  result.truthCorners = static_cast<int>(target.vertices.size());
  return result;
}

Scene branchScene(const BranchStructure& structure, const BranchPlacement& placement) {
  Scene scene;
  scene.kind = "branches";
  const auto toMm = [&placement](const glm::dvec3& u) {
    return placement.centreMm + (u - glm::dvec3(0.5)) * placement.cubeEdgeMm;
  };
  for (const Branch& branch : structure.branches) {
    if (branch.lines() < 1) {
      continue;
    }
    Polyline line;
    for (std::size_t index : branch.vertices) {
      line.pointsMm.push_back(toMm(structure.vertices[index]));
    }
    line.colour = placement.lineColour;
    line.widthMm = placement.lineWidthMm;
    scene.polylines.push_back(std::move(line));
  }
  const std::size_t targetStart = structure.branches[structure.targetBranch].vertices.empty()
                                      ? structure.vertices.size()
                                      : structure.branches[structure.targetBranch].vertices.front();
  for (std::size_t i = 0; i < structure.vertices.size(); ++i) {
    Box box;
    box.centreMm = toMm(structure.vertices[i]);
    box.sizeMm = glm::dvec3(placement.vertexCubeMm);
    box.colour = i == targetStart ? placement.targetColour : placement.lineColour;
    scene.boxes.push_back(box);
  }
  if (targetStart < structure.vertices.size()) {
    Marker marker;
    marker.positionMm = toMm(structure.vertices[targetStart]);
    marker.sizeMm = placement.vertexCubeMm;
    marker.colour = placement.targetColour;
    marker.label = "target-start";
    scene.markers.push_back(marker);
  }
  return scene;
}

} // namespace depthcue::stimuli
