#pragma once

// The session's side of the renderer: draws a prepared trial on the session's display, one
// frame at a given time (animation, such as the cylinder's spin, is a function of time, never
// of the frame count). Geometry goes through the display renderer, volumes through the ray
// caster; a scene with both draws its geometry first and casts the rays over it, so the two
// are depth-composited (the volume renderers' geometry layer, volume_display.hpp). Needs a
// current GlContext.

#include "depthcue/experiments/controller.hpp"
#include "depthcue/protocols/display_description.hpp"
#include "depthcue/renderer/display_renderer.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace depthcue::experiments {

// One frame as the display would show it; exactly one member is set, by display kind.
struct PresentedFrame {
  std::optional<renderer::LightFieldFrame> lightField;
  std::optional<renderer::Image8> monitor;
  std::optional<renderer::StereoFrame> stereo;
};

class DisplayPresenter {
public:
  explicit DisplayPresenter(const protocols::DisplayDescription& display);
  ~DisplayPresenter();
  DisplayPresenter(const DisplayPresenter&) = delete;
  DisplayPresenter& operator=(const DisplayPresenter&) = delete;

  // Uploads the trial's scene (geometry tessellation, volume textures) once per trial.
  void setTrial(const PreparedTrial& trial);
  // Renders the frame at `timeS` seconds after the exposure started.
  PresentedFrame render(double timeS);
  // 2D and stereo monitors: the mouse rotation of the scene for the frames that follow (the
  // light field needs none: the subject walks around the scene).
  void setOrbit(const renderer::OrbitRotation& orbit);

private:
  struct State;
  std::unique_ptr<State> state_;
};

// Writes a frame's images into `directory` (created): a light field gives views/ (every
// projector), framelets/ and simulated_design_viewer.png (what the design viewer sees, through
// the light field simulator); a 2D monitor monitor.png; a stereo monitor left.png, right.png,
// composed.png. Returns the files written, relative to `directory`.
std::vector<std::string> writeFrameImages(const protocols::DisplayDescription& display,
                                          const PresentedFrame& frame,
                                          const std::filesystem::path& directory);

} // namespace depthcue::experiments
