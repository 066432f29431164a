#pragma once

// What an eye in front of the light field display sees, computed from the projector views.
//
// Model (DESIGN.md): the holographic screen passes light sharply in the horizontal direction
// (angular spread Φ) and scatters it widely in the vertical one. So at a screen point S the
// light reaching an eye at Q comes from those projectors whose horizontal ray E→S continues
// towards Q; the vertical position of the eye does not select projectors. Each projector p
// contributes the colour its view shows at S, weighted by the screen's horizontal angular
// profile evaluated at the angle between the ray's exit direction and the direction S→Q:
//
//   I(S, Q) = Σ_p g(α_p(S) − β(S, Q)) · Δα_p(S) · L_p(S)
//
// with α_p = atan((S_x − E_x)/(−E_z)) the exit angle of projector p's ray, β =
// atan((Q_x − S_x)/Q_z) the direction to the eye, g a Gaussian of full width at half
// maximum Φ normalised to unit area, and Δα_p the angular interval projector p covers (half
// the gap to each neighbour in exit angle). A dense projector row therefore sums to the
// projectors' colour; a row sparser than Φ shows dark gaps, as the real screen would.

#include "depthcue/protocols/display_description.hpp"
#include "depthcue/renderer/image.hpp"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <span>

namespace depthcue::renderer {

struct SimulatorOptions {
  int widthPx = 1000; // simulated image of the whole screen rectangle
  int heightPx = 800;
  // Profile truncation in standard deviations (beyond it a projector's weight is ignored).
  double cutoffSigmas = 4.0;
};

// The image of the screen (row 0 at the top of the screen, x from left to right) seen from
// `eyeMm`. `views` are RGBA8 images, one per projector in projector order, each of that
// projector's resolution with row 0 at the top of its rectangle.
// Throws InputError when the views do not match the display's projectors.
ImageF simulateLightFieldView(const protocols::LightFieldDisplay& display,
                              std::span<const Image8> views, const glm::dvec3& eyeMm,
                              const SimulatorOptions& options = {});

// Centre of simulated pixel (column, row) on the screen plane, in mm.
glm::dvec2 simulatedPixelCentreMm(const protocols::LightFieldDisplay& display,
                                  const SimulatorOptions& options, double column, double row);

} // namespace depthcue::renderer
