#include "depthcue/renderer/display_analytics_tables.hpp"

namespace depthcue::renderer {

AnalyticsTables analyticsTables(const protocols::LightFieldDisplay& display,
                                double wantedPointSizeMm, const std::optional<BoxMm>& box) {
  AnalyticsTables tables;
  if (box) {
    tables.outOfRange = projectorsOutOfRange(display, *box);
  }
  tables.closestViewingDistanceMm = closestViewingDistanceMm(display);
  for (double depthMm : kStudyPointSizeDepthsMm) {
    tables.pointSizes.push_back({depthMm, pointSizeMm(display, depthMm)});
  }
  const DepthBudget budget = depthBudget(display, wantedPointSizeMm);
  // Viewers must be in front of the extreme point at z = D.
  std::vector<double> viewerZMm;
  for (double z : kStudyViewerZMm) {
    if (z > budget.depthMm) {
      viewerZMm.push_back(z);
    }
  }
  tables.grid = distortionGrid(display, budget, kStudyViewerYMm, viewerZMm);
  return tables;
}

} // namespace depthcue::renderer
