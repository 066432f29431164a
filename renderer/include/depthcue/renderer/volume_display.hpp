#pragma once

// Volume ray casting through a whole display, following display_renderer.hpp: every
// projector of a light field drawn into its framelet tile (corrected, packed), the 2D
// monitor's camera, both eyes of a stereo monitor. Needs a current GlContext.
//
// A scene with geometry as well: each view first draws the geometry (same camera or
// projector, depth-tested) into a layer of the target's size, then casts the rays over it
// (VolumeRaycaster's geometry layer), so the two are depth-composited. Without geometry the
// images are those of the volume alone, bit for bit.

#include "depthcue/protocols/display_description.hpp"
#include "depthcue/renderer/display_renderer.hpp"
#include "depthcue/renderer/framebuffer.hpp"
#include "depthcue/renderer/geometry_renderer.hpp"
#include "depthcue/renderer/volume_raycaster.hpp"

#include <memory>

namespace depthcue::renderer {

struct VolumeViewOptions {
  VolumeFrame frame;
  OrbitRotation orbit;             // 2D / stereo: the mouse-rotation orbit
  ClipRangeMm clip{10.0, 10000.0}; // 2D / stereo: clip range of the camera
};

// One camera view of `width` × `height` into a fresh target of `format`, read back (row 0 at
// the top). Float targets keep X-ray sums above 1 and the hit positions of RaycastOutput.
ImageF renderVolumeCamera(VolumeRaycaster& raycaster, const CameraMatrices& camera, int width,
                          int height, ColourFormat format, const VolumeFrame& frame);

// `geometry`: the scene's geometry (uploaded with straight segments, as CameraRenderer does)
// drawn under the volume through the same camera; null for the volume alone.
Image8 renderVolumeMonitor(VolumeRaycaster& raycaster, const protocols::MonitorDisplay& display,
                           const VolumeViewOptions& view = {},
                           const GeometryRenderer* geometry = nullptr);

StereoFrame renderVolumeStereo(VolumeRaycaster& raycaster,
                               const protocols::StereoMonitorDisplay& display,
                               const VolumeViewOptions& view = {},
                               const GeometryRenderer* geometry = nullptr);

// Every projector's view of a light field, like LightFieldRenderer for geometry.
class VolumeLightFieldRenderer {
public:
  explicit VolumeLightFieldRenderer(const protocols::LightFieldDisplay& display);
  ~VolumeLightFieldRenderer();
  VolumeLightFieldRenderer(const VolumeLightFieldRenderer&) = delete;
  VolumeLightFieldRenderer& operator=(const VolumeLightFieldRenderer&) = delete;

  // The scene's geometry, drawn under the volume in every view from now on: tessellated with
  // the light field's edge splitting (largest screen error maxSplitErrorPx projector pixels,
  // as LightFieldRenderer). A scene without geometry (volumes only) clears it.
  void setGeometry(const stimuli::Scene& scene,
                   double maxSplitErrorPx = RenderOptions{}.maxSplitErrorPx);

  // Draws every framelet (without reading it back) and waits for the GPU: the work of one 3D
  // frame as the display's video signal would need it.
  void draw(VolumeRaycaster& raycaster, const VolumeFrame& frame) const;
  // Draws, reads back, corrects and packs: the views (top row first) and the framelets.
  LightFieldFrame render(VolumeRaycaster& raycaster, const VolumeFrame& frame) const;

  const FrameletLayout& layout() const { return layout_; }
  int projectorCount() const;

private:
  struct State;
  std::unique_ptr<State> state_;
  FrameletLayout layout_;
};

} // namespace depthcue::renderer
