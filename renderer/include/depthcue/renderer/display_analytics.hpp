#pragma once

// Light field display analytics (DESIGN.md, "Analytics"; the seed study's chapter 3.5):
// depth-dependent point size, closest viewing distance, depth budget, fixed-viewer
// distortion, and out-of-range detection. Plain C++; the application layer plots them.

#include "depthcue/protocols/display_description.hpp"
#include "depthcue/stimuli/scene.hpp"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <span>
#include <vector>

namespace depthcue::renderer {

// s(z) = s0 + 2 |z| tan(Φ/2): the smallest point the display shows at depth z (mm, either
// side of the screen).
double pointSizeMm(const protocols::LightFieldDisplay& display, double depthMm);

// N = (L/2) cot(θ/2): the closest viewing distance at which a viewer on the axis still sees
// light from every part of the screen (L = screen width).
double closestViewingDistanceMm(const protocols::LightFieldDisplay& display);

// Largest angle between neighbouring emitters seen from the screen centre (radians); views
// blend when it is below Φ.
double largestEmitterPitchRad(const protocols::LightFieldDisplay& display);

struct DepthBudget {
  double wantedPointSizeMm = 0.0; // s_z
  double depthMm = 0.0;           // D = (s_z − s0) / Φ, Φ in radians
  double usableHeightMm = 0.0;    // H = (N − D) · screen height / N
};

// The depth budget for a wanted point size (the seed's equations as given; D uses the
// small-angle form of s(z), so s(D) exceeds s_z by a relative ~Φ²/12).
// Throws DomainError when s_z < s0 or when D reaches N (no usable height left).
DepthBudget depthBudget(const protocols::LightFieldDisplay& display, double wantedPointSizeMm);

// Ŝ_y = V_y − V_z (V_y − P_y) / (V_z − P_z): where a viewer at (V_y, V_z) sees point
// (P_y, P_z) on the screen plane.
double screenYSeenFrom(double viewerYMm, double viewerZMm, double pointYMm, double pointZMm);

struct ViewerDistortion {
  double viewerYMm = 0.0;
  double viewerZMm = 0.0;
  double screenErrorMm = 0.0; // ΔS_y = |Ŝ_y − S_y|
  double angleRad = 0.0;      // ε = atan(ΔS_y / V_z)
};

// The fixed-viewer distortion for a real viewer at (viewerYMm, viewerZMm): the display draws
// P where the design viewer V̂ would see it (Ŝ_y), the real viewer would see the real point
// at S_y. Throws DomainError unless the viewer is in front of the point (V_z > P_z).
ViewerDistortion fixedViewerDistortion(const protocols::DesignViewerMm& design, double viewerYMm,
                                       double viewerZMm, double pointYMm, double pointZMm);

// Distortion over a grid of viewer positions, at the extreme scene point (P_y = H, P_z = D)
// of `budget` (DESIGN.md). Cells are stored z-major: cell(iy, iz) = cells[iz * ny + iy].
struct DistortionGrid {
  DepthBudget budget;
  std::vector<double> viewerYMm;
  std::vector<double> viewerZMm;
  std::vector<ViewerDistortion> cells;

  const ViewerDistortion& cell(std::size_t iy, std::size_t iz) const {
    return cells[iz * viewerYMm.size() + iy];
  }
  const ViewerDistortion& largest() const; // the cell with the largest ε (grid non-empty)
};

// Throws DomainError when a viewer z is not beyond D, or a list is empty.
DistortionGrid distortionGrid(const protocols::LightFieldDisplay& display,
                              const DepthBudget& budget, std::span<const double> viewerYMm,
                              std::span<const double> viewerZMm);

// An axis-aligned box in scene coordinates (mm), min <= max componentwise.
struct BoxMm {
  glm::dvec3 minMm{0.0};
  glm::dvec3 maxMm{0.0};
};

// How one projector sees a box. x_s and y_s are each monotone in every coordinate of P with
// the others fixed, so their extremes over the box are at its corners: the 8 corners give the
// exact bounds.
struct ProjectorRange {
  int projector = 0;
  bool projectable = true; // false: part of the box is behind the emitter or beyond the viewer
  glm::dvec2 ndcMin{0.0};  // bounds of the box's projection (only when projectable)
  glm::dvec2 ndcMax{0.0};
  bool outsideLeft = false; // ndcMin.x < −1, and so on
  bool outsideRight = false;
  bool outsideBottom = false;
  bool outsideTop = false;

  bool outOfRange() const {
    return !projectable || outsideLeft || outsideRight || outsideBottom || outsideTop;
  }
};

// The box around everything a scene draws: polyline points (widened by half the line width),
// boxes, rectangles, markers (their size), and volumes (a spinning volume by the cube around
// its bounding sphere, so the box holds it at every time). Empty for an empty scene.
std::optional<BoxMm> sceneBoundingBox(const stimuli::Scene& scene);

// Every projector's range for the box, in projector order.
std::vector<ProjectorRange> projectorRanges(const protocols::LightFieldDisplay& display,
                                            const BoxMm& box);
// Only the projectors that would project part of the box outside their rectangle (or cannot
// project it at all).
std::vector<ProjectorRange> projectorsOutOfRange(const protocols::LightFieldDisplay& display,
                                                 const BoxMm& box);

} // namespace depthcue::renderer
