#pragma once

// Renders a scene's geometry through a whole display: every projector of a light field
// (packed into framelets, with the per-projector correction pass), the 2D monitor's camera,
// or both eyes of a stereo monitor composed into its output format. Needs a current GlContext.

#include "depthcue/protocols/display_description.hpp"
#include "depthcue/renderer/framelets.hpp"
#include "depthcue/renderer/geometry_renderer.hpp"
#include "depthcue/renderer/image.hpp"
#include "depthcue/renderer/monitor_camera.hpp"
#include "depthcue/stimuli/scene.hpp"

#include <glm/vec4.hpp>
#include <memory>
#include <optional>
#include <vector>

namespace depthcue::renderer {

// How the light field's views reach the framelets.
enum class LightFieldTarget {
  PerView,       // one view-sized target, drawn and read back per projector, packed on the CPU
  FrameletTiles, // one framelet-sized target, 16 views drawn into its tiles, one readback each
};

struct RenderOptions {
  glm::vec4 background{0.0f, 0.0f, 0.0f, 1.0f};
  // PerView measured faster on Mesa llvmpipe (`depthcue bench display` compares both).
  LightFieldTarget lightFieldTarget = LightFieldTarget::PerView;
  // Light field: largest screen error of a split edge, in projector pixels.
  double maxSplitErrorPx = 0.25;
  // 2D / stereo: the mouse-rotation orbit, and the clip range around the screen.
  OrbitRotation orbit;
  ClipRangeMm clip{10.0, 10000.0};
};

// The framelet layout of a light field display file: its own <framelets>, which the renderer
// packs as they stand.
inline const FrameletLayout& frameletLayoutOf(const protocols::LightFieldDisplay& display) {
  return display.framelets;
}

struct LightFieldFrame {
  std::vector<Image8> views;     // one per projector, top row first, corrected
  std::vector<Image8> framelets; // the video signal: views packed under headers
};

// Holds what rendering a light field needs across frames: the programs, the framelet-sized
// target, the projectors' parameters and their correction tables (read once, here).
class LightFieldRenderer {
public:
  LightFieldRenderer(const protocols::LightFieldDisplay& display, const RenderOptions& options);
  ~LightFieldRenderer();
  LightFieldRenderer(const LightFieldRenderer&) = delete;
  LightFieldRenderer& operator=(const LightFieldRenderer&) = delete;

  // Tessellates (with the light field's edge splitting) and uploads the scene's geometry.
  void setScene(const stimuli::Scene& scene);
  // Draws every projector's view, applies the corrections and packs the framelets.
  LightFieldFrame render() const;

private:
  LightFieldFrame renderPerView() const;
  LightFieldFrame renderFrameletTiles() const;

public:
  const FrameletLayout& layout() const { return layout_; }

private:
  struct State;
  std::unique_ptr<State> state_;
  FrameletLayout layout_;
  RenderOptions options_;
};

// One-shot convenience: a LightFieldRenderer for one scene and one frame.
LightFieldFrame renderLightField(const protocols::LightFieldDisplay& display,
                                 const stimuli::Scene& scene, const RenderOptions& options = {});

struct StereoFrame {
  Image8 left;
  Image8 right;
  Image8 composed; // in the display's output format
};

// What rendering through a linear camera needs across frames: the programs, a target of the
// monitor's resolution and the uploaded scene. Serves the 2D monitor (one camera) and the
// stereo monitor (two eyes into the same target, one after the other).
class CameraRenderer {
public:
  CameraRenderer(int widthPx, int heightPx, const RenderOptions& options);
  ~CameraRenderer();
  CameraRenderer(const CameraRenderer&) = delete;
  CameraRenderer& operator=(const CameraRenderer&) = delete;

  // Tessellates and uploads the scene's geometry (once per scene).
  void setScene(const stimuli::Scene& scene);

  // The "2D with mouse" rotation for the frames that follow.
  void setOrbit(const OrbitRotation& orbit) { options_.orbit = orbit; }

  Image8 renderMonitor(const protocols::MonitorDisplay& display) const;
  StereoFrame renderStereo(const protocols::StereoMonitorDisplay& display) const;

private:
  Image8 draw(const glm::dmat4& viewProjection) const;

  struct State;
  std::unique_ptr<State> state_;
  RenderOptions options_;
};

// One-shot conveniences: a CameraRenderer for one scene and one frame.
Image8 renderMonitor(const protocols::MonitorDisplay& display, const stimuli::Scene& scene,
                     const RenderOptions& options = {});
StereoFrame renderStereo(const protocols::StereoMonitorDisplay& display,
                         const stimuli::Scene& scene, const RenderOptions& options = {});

// Combines two eye images (same size, RGBA) into the stereo output format:
//   anaglyph red–cyan: red from the left eye, green and blue from the right;
//   side-by-side / top-bottom: each eye squeezed to half the width / height (nearest
//     column / row pairs averaged), left or top first;
//   row-interleaved: even rows (0, 2, …) from the left eye, odd rows from the right;
//   quad-buffered: the left eye (the subject window shows each eye in its own back buffer).
Image8 composeStereo(const Image8& left, const Image8& right, protocols::StereoOutput output);

} // namespace depthcue::renderer
