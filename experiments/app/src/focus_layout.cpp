#include "focus_layout.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/core/quoted_text.hpp"
#include "depthcue/core/random.hpp"
#include "depthcue/experiments/session_runner.hpp"
#include "depthcue/experiments/session_setup.hpp"
#include "depthcue/experiments/trial_plan.hpp"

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

void placeLayout(const SquareLayout& layout, const glm::dvec3& cameraMm,
                 analysis::FocusStackInput& input) {
  for (std::size_t s = 0; s < layout.squares.size(); ++s) {
    analysis::SquareOutline outline;
    for (std::size_t k = 0; k < 4; ++k) {
      const glm::dvec3& p = layout.squares[s][k];
      outline.cornersMm[k] =
          analysis::projectToScreenPlane({p.x, p.y, p.z}, {cameraMm.x, cameraMm.y, cameraMm.z});
    }
    outline.depthMm = layout.squares[s][0].z;
    outline.label = fmt::format("sq{}", s + 1);
    input.squares.push_back(outline);
  }
  for (std::size_t k = 0; k < 4; ++k) {
    input.markerCentresMm[k] = {layout.markers[k].x, layout.markers[k].y};
  }
}

analysis::GreyImage greyOf(const renderer::Image8& image) {
  analysis::GreyImage grey{image.width, image.height, {}};
  grey.pixels.resize(static_cast<std::size_t>(image.width) * image.height);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      double v = 0.0;
      if (image.channels >= 3) {
        v = 0.2126 * image.at(x, y, 0) + 0.7152 * image.at(x, y, 1) + 0.0722 * image.at(x, y, 2);
      } else {
        v = image.at(x, y, 0);
      }
      grey.pixels[static_cast<std::size_t>(y) * image.width + x] = static_cast<float>(v / 255.0);
    }
  }
  return grey;
}

} // namespace depthcue::app
