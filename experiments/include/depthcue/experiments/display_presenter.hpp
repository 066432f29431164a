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
#include "depthcue/renderer/frame_images.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace depthcue::experiments {

// One frame as the display would show it (renderer/frame_images.hpp, which also writes it).
using PresentedFrame = renderer::PresentedFrame;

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

} // namespace depthcue::experiments
