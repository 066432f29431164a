#pragma once

// The branch-counting stimulus (experiment 4): B branches, each a chain of L connected lines
// (L uniform in [Lmin, Lmax]) through random vertices in the unit cube, a small cube at every
// vertex, the target branch's first vertex marked red.
//
// Placement (the study's cylinder test, made exact): every line is the axis of a cylinder of
// radius r. A branch's first vertex is accepted if it is at least r from every existing line
// and from every branch's first vertex. Each next vertex v after vertex u is accepted if the
// new line [u, v] is at least r from every existing line except the branch's own previous
// line (which shares u), and v is at least r from that previous line (so a bend never folds
// back onto itself). A vertex is retried up to maxAttemptsPerVertex times; when it cannot be
// placed, its branch ends there and the branch's remaining vertices are counted as unplaced.
//
// Truth: the study's subjects count the "corners" of the target branch and are scored
// against "the number of nodes that exists in the branch"; corners are therefore every vertex
// of the target branch, its first and last included: placed lines + 1.

#include "depthcue/stimuli/scene.hpp"

#include <cstdint>
#include <vector>

namespace depthcue::stimuli {

struct BranchParams {
  int branches = 20;         // B ≥ 1
  int minLines = 1;          // Lmin ≥ 1
  int maxLines = 5;          // Lmax ≥ Lmin
  double minDistance = 0.05; // r, in unit-cube units, 0 ≤ r < √3
  int maxAttemptsPerVertex = 100;
  std::uint64_t seed = 0;
};

struct Branch {
  std::vector<std::size_t> vertices; // indices into BranchStructure::vertices, in chain order
  int requestedLines = 0;            // the L drawn for this branch
  int lines() const { return vertices.empty() ? 0 : static_cast<int>(vertices.size()) - 1; }
};

struct BranchStructure {
  std::vector<glm::dvec3> vertices; // in the unit cube [0, 1]³
  std::vector<Branch> branches;
  std::size_t targetBranch = 0;
  int truthCorners = 0;     // vertices of the target branch (see above)
  int unplacedVertices = 0; // requested vertices that could not be placed
};

// The generator's random draws, in order, from Random(deriveStreamSeed(seed,
// kBranchStream)): the target index below(B); then per branch its L = integer(Lmin, Lmax)
// and its vertices, each attempt three uniform() coordinates (x, y, z).
inline constexpr std::uint64_t kBranchStream = 0x6272616E63686573ULL; // "branches"

// Throws InputError for B < 1, Lmin < 1, Lmin > Lmax, r < 0 or r ≥ √3 (no room for any
// second line), attempts < 1; DomainError when not even the target branch's first line fits.
//
// Feasibility for a large r < √3 therefore depends on the seed, by this rule: branches are
// generated in order, and branch 1 meets no obstacle but its own first vertex, so its first
// line always fits; every later branch must keep r from everything before it. When the seed
// makes branch 1 the target, the structure is generated (with many unplaced vertices); when
// it picks a later branch that gets no line, the DomainError names that branch. Only r ≥ √3
// fails for every seed.
BranchStructure generateBranches(const BranchParams& params);

// Where the unit cube goes on the display.
struct BranchPlacement {
  glm::dvec3 centreMm{0.0, 0.0, 0.0};
  double cubeEdgeMm = 200.0; // unit cube → cube of this edge centred at centreMm
  double vertexCubeMm = 4.0; // edge of the small cube at each vertex
  double lineWidthMm = 1.0;
  glm::vec4 lineColour{1.0f, 1.0f, 1.0f, 1.0f};
  glm::vec4 targetColour{1.0f, 0.0f, 0.0f, 1.0f};
};

// One polyline per branch (with ≥ 1 line), one box per vertex (the target's first in the
// target colour), and a marker "target-start" there.
Scene branchScene(const BranchStructure& structure, const BranchPlacement& placement);

} // namespace depthcue::stimuli
