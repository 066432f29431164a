#include "depthcue/renderer/display_analytics.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/renderer/light_field_projection.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <limits>

namespace depthcue::renderer {

double pointSizeMm(const protocols::LightFieldDisplay& display, double depthMm) {
  return display.pointSizeMm + 2.0 * std::abs(depthMm) * std::tan(display.angularSpreadRad / 2.0);
}

double closestViewingDistanceMm(const protocols::LightFieldDisplay& display) {
  return display.screenWidthMm / 2.0 / std::tan(display.fieldOfViewRad / 2.0);
}

double largestEmitterPitchRad(const protocols::LightFieldDisplay& display) {
  std::vector<double> angles;
  for (const protocols::LightFieldProjector& p : display.projectors) {
    angles.push_back(std::atan2(p.emitterMm.x, -p.emitterMm.z));
  }
  std::sort(angles.begin(), angles.end());
  double largest = 0.0;
  for (std::size_t i = 1; i < angles.size(); ++i) {
    largest = std::max(largest, angles[i] - angles[i - 1]);
  }
  return largest;
}

DepthBudget depthBudget(const protocols::LightFieldDisplay& display, double wantedPointSizeMm) {
  if (!(wantedPointSizeMm >= display.pointSizeMm)) {
    throw DomainError(fmt::format("wanted point size {} mm is smaller than the point size on "
                                  "the screen, {} mm",
                                  wantedPointSizeMm, display.pointSizeMm));
  }
  const double n = closestViewingDistanceMm(display);
  DepthBudget budget;
  budget.wantedPointSizeMm = wantedPointSizeMm;
  budget.depthMm = (wantedPointSizeMm - display.pointSizeMm) / display.angularSpreadRad;
  if (!(budget.depthMm < n)) {
    throw DomainError(fmt::format("wanted point size {} mm gives a depth budget of {} mm, not "
                                  "less than the closest viewing distance {} mm",
                                  wantedPointSizeMm, budget.depthMm, n));
  }
  budget.usableHeightMm = (n - budget.depthMm) * display.screenHeightMm / n;
  return budget;
}

double screenYSeenFrom(double viewerYMm, double viewerZMm, double pointYMm, double pointZMm) {
  return viewerYMm - viewerZMm * (viewerYMm - pointYMm) / (viewerZMm - pointZMm);
}

ViewerDistortion fixedViewerDistortion(const protocols::DesignViewerMm& design, double viewerYMm,
                                       double viewerZMm, double pointYMm, double pointZMm) {
  if (!(viewerZMm > pointZMm) || !(design.zMm > pointZMm)) {
    throw DomainError(fmt::format("fixed-viewer distortion: viewer at z = {} mm (design {} mm) "
                                  "is not in front of the point at z = {} mm",
                                  viewerZMm, design.zMm, pointZMm));
  }
  ViewerDistortion d;
  d.viewerYMm = viewerYMm;
  d.viewerZMm = viewerZMm;
  const double drawn = screenYSeenFrom(design.yMm, design.zMm, pointYMm, pointZMm);
  const double real = screenYSeenFrom(viewerYMm, viewerZMm, pointYMm, pointZMm);
  d.screenErrorMm = std::abs(drawn - real);
  d.angleRad = std::atan(d.screenErrorMm / viewerZMm);
  return d;
}

const ViewerDistortion& DistortionGrid::largest() const {
  return *std::max_element(
      cells.begin(), cells.end(),
      [](const ViewerDistortion& a, const ViewerDistortion& b) { return a.angleRad < b.angleRad; });
}

DistortionGrid distortionGrid(const protocols::LightFieldDisplay& display,
                              const DepthBudget& budget, std::span<const double> viewerYMm,
                              std::span<const double> viewerZMm) {
  if (viewerYMm.empty() || viewerZMm.empty()) {
    throw DomainError("distortion grid: needs at least one viewer y and one viewer z");
  }
  DistortionGrid grid;
  grid.budget = budget;
  grid.viewerYMm.assign(viewerYMm.begin(), viewerYMm.end());
  grid.viewerZMm.assign(viewerZMm.begin(), viewerZMm.end());
  for (double z : viewerZMm) {
    for (double y : viewerYMm) {
      grid.cells.push_back(
          fixedViewerDistortion(display.viewer, y, z, budget.usableHeightMm, budget.depthMm));
    }
  }
  return grid;
}

std::vector<ProjectorRange> projectorRanges(const protocols::LightFieldDisplay& display,
                                            const BoxMm& box) {
  std::vector<ProjectorRange> ranges;
  for (int i = 0; i < static_cast<int>(display.projectors.size()); ++i) {
    const LightFieldProjectionParams params = lightFieldProjectionParams(display, i);
    ProjectorRange range;
    range.projector = i;
    range.ndcMin = glm::dvec2(std::numeric_limits<double>::infinity());
    range.ndcMax = glm::dvec2(-std::numeric_limits<double>::infinity());
    for (int corner = 0; corner < 8; ++corner) {
      const glm::dvec3 p((corner & 1) != 0 ? box.maxMm.x : box.minMm.x,
                         (corner & 2) != 0 ? box.maxMm.y : box.minMm.y,
                         (corner & 4) != 0 ? box.maxMm.z : box.minMm.z);
      if (!isProjectable(params, p)) {
        range.projectable = false;
        break;
      }
      const glm::dvec2 ndc = projectLightField(params, p).ndc;
      range.ndcMin = glm::min(range.ndcMin, ndc);
      range.ndcMax = glm::max(range.ndcMax, ndc);
    }
    if (range.projectable) {
      range.outsideLeft = range.ndcMin.x < -1.0;
      range.outsideRight = range.ndcMax.x > 1.0;
      range.outsideBottom = range.ndcMin.y < -1.0;
      range.outsideTop = range.ndcMax.y > 1.0;
    } else {
      range.ndcMin = range.ndcMax = glm::dvec2(0.0);
    }
    ranges.push_back(range);
  }
  return ranges;
}

std::optional<BoxMm> sceneBoundingBox(const stimuli::Scene& scene) {
  std::optional<BoxMm> box;
  const auto add = [&](const glm::dvec3& centre, const glm::dvec3& halfSize) {
    const glm::dvec3 lo = centre - glm::abs(halfSize);
    const glm::dvec3 hi = centre + glm::abs(halfSize);
    if (!box) {
      box = BoxMm{lo, hi};
    } else {
      box->minMm = glm::min(box->minMm, lo);
      box->maxMm = glm::max(box->maxMm, hi);
    }
  };
  for (const stimuli::Polyline& line : scene.polylines) {
    for (const glm::dvec3& p : line.pointsMm) {
      add(p, glm::dvec3(0.5 * line.widthMm));
    }
  }
  for (const stimuli::Box& b : scene.boxes) {
    add(b.centreMm, 0.5 * b.sizeMm);
  }
  for (const stimuli::Rectangle& r : scene.rectangles) {
    add(r.centreMm, glm::dvec3(0.5 * r.widthMm, 0.5 * r.heightMm, 0.0));
  }
  for (const stimuli::Marker& m : scene.markers) {
    add(m.positionMm, glm::dvec3(0.5 * m.sizeMm));
  }
  for (const stimuli::VolumeInstance& v : scene.volumes) {
    const glm::dvec3 half = 0.5 * v.volume.extentMm();
    // A still volume is axis-aligned about its centre; a spinning one sweeps its bounding
    // sphere at most.
    add(v.centreMm, v.spinDegPerS == 0.0 ? half : glm::dvec3(glm::length(half)));
  }
  return box;
}

std::vector<ProjectorRange> projectorsOutOfRange(const protocols::LightFieldDisplay& display,
                                                 const BoxMm& box) {
  std::vector<ProjectorRange> out;
  for (const ProjectorRange& r : projectorRanges(display, box)) {
    if (r.outOfRange()) {
      out.push_back(r);
    }
  }
  return out;
}

} // namespace depthcue::renderer
