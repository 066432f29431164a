#include "focus_layout.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/core/quoted_text.hpp"
#include "depthcue/core/random.hpp"
#include "depthcue/experiments/session_runner.hpp"
#include "depthcue/experiments/session_setup.hpp"
#include "depthcue/experiments/trial_plan.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace depthcue::app {

// Where a camera stands by default: where the display expects its viewer.
glm::dvec3 designViewerOf(const protocols::DisplayDescription& display) {
  if (const auto* lightField = display.lightField()) {
    return {0.0, lightField->viewer.yMm, lightField->viewer.zMm};
  }
  if (const auto* monitor = display.monitor2d()) {
    return {0.0, 0.0, monitor->viewingDistanceMm};
  }
  return {0.0, 0.0, display.stereoMonitor()->monitor.viewingDistanceMm};
}

// The photograph as a camera writes it: RGB, opaque, optional sensor noise, 8 bits.
renderer::Image8 exposed(const renderer::ImageF& rgba, double noiseSd, std::uint64_t seed) {
  renderer::ImageF image = rgba;
  Random rng(seed);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      for (int c = 0; c < 3; ++c) {
        if (noiseSd > 0.0) {
          image.at(x, y, c) += static_cast<float>(noiseSd * rng.normal());
        }
      }
      image.at(x, y, 3) = 1.0f;
    }
  }
  return renderer::toImage8(image);
}

// The focus-squares scene of a protocol: its first trial (every trial shows the same scene).
stimuli::Scene focusSquaresScene(const protocols::Protocol& protocol) {
  if (protocol.controller() != "focus-squares") {
    throw InputError(fmt::format("experiment is {}; a focus stack needs focus-squares",
                                 quotedText(protocol.controller())),
                     protocol.experimentSourceLocation());
  }
  const auto controller = experiments::configuredController(protocol);
  const experiments::TrialPlan plan = experiments::planTrials(protocol, 1);
  return experiments::regenerateTrial(*controller, plan, plan.trials.front(), std::nullopt)
      .prepared.scene;
}

SquareLayout squareLayoutOf(const stimuli::Scene& scene, const std::string& source) {
  SquareLayout layout;
  for (const auto& line : scene.polylines) {
    if (line.closed && line.pointsMm.size() == 4 && line.pointsMm[0].z == line.pointsMm[1].z &&
        line.pointsMm[0].z == line.pointsMm[2].z && line.pointsMm[0].z == line.pointsMm[3].z) {
      layout.squares.push_back(
          {line.pointsMm[0], line.pointsMm[1], line.pointsMm[2], line.pointsMm[3]});
    }
  }
  std::vector<glm::dvec3> markers;
  for (const auto& r : scene.rectangles) {
    if (r.filled && r.centreMm.z == 0.0) {
      markers.push_back(r.centreMm);
      layout.markerHalfMm = std::max(layout.markerHalfMm, 0.5 * std::hypot(r.widthMm, r.heightMm));
    }
  }
  if (layout.squares.empty()) {
    throw InputError(fmt::format("{}: the scene has no squares (closed four-corner lines at one "
                                 "depth) to measure",
                                 source));
  }
  if (markers.size() != 4) {
    throw InputError(fmt::format("{}: the scene has {} filled markers on the screen plane; a focus "
                                 "stack needs 4 (focus-squares parameter markerSizeMm > 0)",
                                 source, markers.size()));
  }
  // The same corner rule as analysis::findMarkers, in screen coordinates (y up).
  const auto pick = [&](auto key) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < 4; ++i) {
      if (key(markers[i]) > key(markers[best])) {
        best = i;
      }
    }
    return markers[best];
  };
  layout.markers = {pick([](const glm::dvec3& p) { return -p.x + p.y; }),
                    pick([](const glm::dvec3& p) { return p.x + p.y; }),
                    pick([](const glm::dvec3& p) { return p.x - p.y; }),
                    pick([](const glm::dvec3& p) { return -p.x - p.y; })};
  return layout;
}

analysis::EdgeSelection edgesOption(Args& args, analysis::EdgeSelection fallback) {
  const auto text = args.option("edges");
  if (!text) {
    return fallback;
  }
  for (const auto edges : {analysis::EdgeSelection::All, analysis::EdgeSelection::Vertical,
                           analysis::EdgeSelection::Horizontal}) {
    if (*text == analysis::edgeSelectionName(edges)) {
      return edges;
    }
  }
  args.fail(fmt::format("--edges {}: expected all, vertical or horizontal", quotedText(*text)));
}

int apertureSamplesFor(double apertureMm, int maxSamples) {
  const double k = std::ceil((apertureMm / 3.5) * (apertureMm / 3.5));
  return static_cast<int>(std::clamp(k, 16.0, static_cast<double>(std::max(16, maxSamples))));
}

void placeLayout(const SquareLayout& layout, const glm::dvec3& cameraMm,
                 analysis::FocusStackInput& input) {
  constexpr double kClearanceMm = 5.0;
  for (std::size_t s = 0; s < layout.squares.size(); ++s) {
    if (!(cameraMm.z > layout.squares[s][0].z)) {
      throw InputError(fmt::format("the camera at z = {:g} mm is not in front of square {} at "
                                   "z = {:g} mm",
                                   cameraMm.z, s + 1, layout.squares[s][0].z));
    }
  }
  for (std::size_t s = 0; s < layout.squares.size(); ++s) {
    analysis::SquareOutline outline;
    for (std::size_t k = 0; k < 4; ++k) {
      const glm::dvec3& p = layout.squares[s][k];
      outline.cornersMm[k] =
          analysis::projectToScreenPlane({p.x, p.y, p.z}, {cameraMm.x, cameraMm.y, cameraMm.z});
    }
    outline.depthMm = layout.squares[s][0].z;
    outline.label = fmt::format("sq{}", s + 1);
    for (const auto& m : layout.markers) {
      double nearest = 1e300;
      for (std::size_t k = 0; k < 4; ++k) {
        const analysis::PlanePoint a = outline.cornersMm[k];
        const analysis::PlanePoint b = outline.cornersMm[(k + 1) % 4];
        const double dx = b.x - a.x, dy = b.y - a.y;
        const double t =
            std::clamp(((m.x - a.x) * dx + (m.y - a.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
        nearest = std::min(nearest, std::hypot(m.x - (a.x + t * dx), m.y - (a.y + t * dy)));
      }
      if (nearest < layout.markerHalfMm + kClearanceMm) {
        throw InputError(fmt::format("square {} at z = {:g} mm, seen from the camera, comes "
                                     "within {:.1f} mm of the marker at ({:g}, {:g}) mm; move the "
                                     "camera back or the squares nearer the screen",
                                     s + 1, outline.depthMm, nearest - layout.markerHalfMm, m.x,
                                     m.y));
      }
    }
    input.squares.push_back(outline);
  }
  for (std::size_t k = 0; k < 4; ++k) {
    input.markerCentresMm[k] = {layout.markers[k].x, layout.markers[k].y};
  }
}

} // namespace depthcue::app
