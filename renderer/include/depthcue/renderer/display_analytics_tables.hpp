#pragma once

// The study's analytics tables for a light field display (`depthcue display analytics`):
// point size over a fixed list of depths, the closest viewing distance, the depth budget for a
// wanted point size and the fixed-viewer distortion over the study's grid of viewers, and
// optionally the projectors that cannot hold a box. Plain C++; the command line prints them.

#include "depthcue/protocols/display_description.hpp"
#include "depthcue/renderer/display_analytics.hpp"

#include <array>
#include <optional>
#include <vector>

namespace depthcue::renderer {

// The study's choice of wanted point size for its distortion plot.
inline constexpr double kStudyWantedPointSizeMm = 2.5;
// Depths at which the table lists the point size (either side of the screen).
inline constexpr std::array<double, 8> kStudyPointSizeDepthsMm = {0,   10,  25,  50,
                                                                  100, 150, 200, 300};
// The distortion grid's viewers: heights y and distances z.
inline constexpr std::array<double, 9> kStudyViewerYMm = {-200, -150, -100, -50, 0,
                                                          50,   100,  150,  200};
inline constexpr std::array<double, 8> kStudyViewerZMm = {250,  500,  750,  1000,
                                                          1500, 2000, 3000, 5000};

struct PointSizeAtDepth {
  double depthMm = 0.0;
  double pointSizeMm = 0.0;
};

struct AnalyticsTables {
  double closestViewingDistanceMm = 0.0;
  std::vector<PointSizeAtDepth> pointSizes; // at kStudyPointSizeDepthsMm
  // At the extreme point (P_y = H, P_z = D) of the depth budget (grid.budget), for the viewers
  // of kStudyViewerYMm x kStudyViewerZMm that are in front of D.
  DistortionGrid grid;
  std::optional<std::vector<ProjectorRange>> outOfRange; // only with a box
};

// Throws DomainError where depthBudget() does (a wanted point size below the screen's, or no
// usable height left).
AnalyticsTables analyticsTables(const protocols::LightFieldDisplay& display,
                                double wantedPointSizeMm, const std::optional<BoxMm>& box);

} // namespace depthcue::renderer
