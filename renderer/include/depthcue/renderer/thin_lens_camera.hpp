#pragma once

// A thin-lens camera in front of a display (`depthcue display photograph`, `display
// focus-stack`): does the display give an accommodation cue?
//
// The light a display sends out is its radiance on the screen plane per direction, which is
// what the viewer simulator computes for one eye position. A lens of aperture A focused at
// distance F (the plane z = c_z − F, for a camera centred at c looking down −z) sums, into one
// sensor pixel, the rays from every aperture point Q through one point P of that plane. Each
// such ray crossed the screen at S = Q + (P − Q)·Q_z / (Q_z − P_z) and carries the radiance the
// screen sends from S toward Q. So a photograph is the average, over K points Q_k spread over
// the aperture disc, of the screen image seen from Q_k sampled at S_k (shift-and-add, as in
// synthetic-aperture light field photography). A point the display reconstructs at depth z
// lines up across the samples only when P_z = z, and only as well as the display's angular
// resolution lets it. The photograph's pixels are the screen plane as seen from the aperture
// centre: pixel (column, row) shows P on the line from c through that pixel's screen point.

#include "depthcue/protocols/display_description.hpp"
#include "depthcue/renderer/image.hpp"
#include "depthcue/renderer/light_field_simulator.hpp"
#include "depthcue/stimuli/scene.hpp"

#include <glm/vec3.hpp>
#include <memory>
#include <span>
#include <vector>

namespace depthcue::renderer {

// The screen as seen from each of several eye points: RGBA float images on one pixel grid
// spanning `screen` (row 0 at the top edge).
struct ScreenViews {
  protocols::ScreenRectMm screen;
  std::vector<glm::dvec3> eyesMm;
  std::vector<ImageF> images;
};

// `samples` points over the aperture disc of diameter `apertureMm` centred on `centreMm`, in
// the plane z = centreMm.z: Vogel's sunflower spiral (radius R √((k + ½)/K), angle k times the
// golden angle), which covers a disc evenly for any K. One sample is the centre itself, so
// a one-sample photograph is the pinhole view. Throws DomainError for samples < 1 or a
// negative aperture.
std::vector<glm::dvec3> apertureSamples(const glm::dvec3& centreMm, double apertureMm, int samples);

// The photograph of a camera centred on `centreMm` (the aperture centre) focused at
// `focusMm` (> 0): the shift-and-add average above, on the views' pixel grid, RGBA. Screen
// points outside the views' rectangle are black (the display's surround). Throws DomainError
// when views are empty, their sizes differ, the focus is not in (0, 100 times the camera's
// distance], or the focal plane is not in front of every sample point.
ImageF shiftAndAddPhotograph(const ScreenViews& views, const glm::dvec3& centreMm, double focusMm);

// What the camera photographs: the screen seen from any eye point, RGBA on one pixel grid
// spanning screen() (row 0 at the top edge).
class ScreenViewSource {
public:
  virtual ~ScreenViewSource() = default;
  virtual const protocols::ScreenRectMm& screen() const = 0;
  virtual ImageF viewFrom(const glm::dvec3& eyeMm) const = 0;
};

// `scene` on `display`, rendered once here (needs a current GlContext; viewFrom does not).
// A light field: its projector views through the viewer simulator at `lightFieldGrid`'s size.
// A 2D monitor: its image on its screen rectangle at its resolution, the same from every
// point (a flat picture). A stereo monitor: the mean of its two eye images, which is what a
// camera without the glasses records. The 8-bit images are read as linear values, as the
// viewer simulator reads the projector views.
std::unique_ptr<ScreenViewSource> screenViewSource(const protocols::DisplayDescription& display,
                                                   const stimuli::Scene& scene,
                                                   const SimulatorOptions& lightFieldGrid);

// The photographs at every focus setting of one camera, built one eye image at a time (the
// memory of the photos and one view, whatever the number of samples): photo k is what
// shiftAndAddPhotograph gives for focusMm[k]. Throws DomainError as it does.
std::vector<ImageF> shiftAndAddPhotographs(const ScreenViewSource& source,
                                           std::span<const glm::dvec3> eyesMm,
                                           const glm::dvec3& centreMm,
                                           std::span<const double> focusMm);

} // namespace depthcue::renderer
