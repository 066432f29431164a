#pragma once

// What a 2D monitor subtends at the eye in front of the screen centre, at its viewing distance
// (`depthcue display info`).

#include "depthcue/protocols/display_description.hpp"

#include <glm/vec2.hpp>

namespace depthcue::renderer {

struct MonitorViewing {
  glm::dvec2 pixelPitchMm{0.0};     // screen size / resolution, x and y
  glm::dvec2 screenAngleRad{0.0};   // the whole screen's width and height
  double centrePixelAngleRad = 0.0; // one pixel's width at the screen centre
};

MonitorViewing monitorViewing(const protocols::MonitorDisplay& monitor);

} // namespace depthcue::renderer
