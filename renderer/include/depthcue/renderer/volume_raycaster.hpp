#pragma once

// GPU ray casting of one volume through any display's ray set-up (fragment shaders over a
// full-viewport triangle; each fragment intersects its ray with the volume's proxy box, the
// unit cube scaled by the volume's physical size and placed by the VolumeInstance).
// Needs a current GlContext. The volume's textures, the transfer function's tables and the
// macro cells live here and are rebuilt only when what they depend on changes.

#include "depthcue/renderer/light_field_projection.hpp"
#include "depthcue/renderer/monitor_camera.hpp"
#include "depthcue/renderer/raycast_options.hpp"
#include "depthcue/renderer/transfer_function.hpp"
#include "depthcue/stimuli/scene.hpp"

#include <cstddef>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>
#include <memory>

namespace depthcue::renderer {

class Framebuffer; // framebuffer.hpp

// A view's rectangle in the bound framebuffer, GL style (x, y from the bottom-left).
struct ViewportPx {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
};

// Per-frame placement: the time of the volume's spin and the background behind it
// (premultiplied RGBA; alpha 0 leaves the ray's own colour and opacity in the target).
struct VolumeFrame {
  double timeS = 0.0;
  glm::vec4 background{0.0f, 0.0f, 0.0f, 1.0f};
};

// Box (texture coordinates [0, 1]³) to world mm: T(centre) · R(spin at timeS) · S(extent) ·
// T(−½): the box's centre at the instance's centre, its edges along the rotated volume axes.
glm::dmat4 volumeBoxToWorld(const stimuli::VolumeInstance& instance, double timeS);

class VolumeRaycaster {
public:
  VolumeRaycaster();
  ~VolumeRaycaster();
  VolumeRaycaster(const VolumeRaycaster&) = delete;
  VolumeRaycaster& operator=(const VolumeRaycaster&) = delete;

  // Uploads the volume (and keeps its placement); throws InputError for an invalid volume.
  void setVolume(const stimuli::VolumeInstance& instance);
  // Samples the function into a 1D table (256 entries for 8-bit data, 4096 otherwise);
  // pre-integration tables and macro-cell flags follow lazily when a draw needs them.
  void setTransferFunction(const TransferFunction& function);
  void setOptions(const RaycastOptions& options);
  const RaycastOptions& options() const;

  // Entries of the 1D table the current function was sampled into (256 for 8-bit volumes,
  // 4096 for 16-bit and float ones, whatever has been built or released since).
  std::size_t transferTableEntries() const;

  // Builds whatever the current options need (programs, gradients, mip levels, tables, cell
  // flags), so the first timed draw does not pay for it. Draws call it too; it does the work
  // once per change of volume, function or options and returns at once otherwise.
  void prepare();

  // Draws into the bound framebuffer's viewport. viewIndex selects the jitter window.
  // `geometry`: the scene's geometry, already drawn for this view (same camera or projector,
  // depth-tested) into another target laid out like the bound one, so the fragment at window
  // pixel (x, y) reads its texel (x, y). Each ray then ends at the geometry's depth and is
  // composited over its colour instead of frame.background: geometry in front hides the
  // volume, volume in front is blended over the geometry. Needs resolutionScale 1 (InputError
  // otherwise: a reduced-resolution ray would not meet its geometry pixel).
  void drawCamera(const CameraMatrices& camera, const ViewportPx& viewport,
                  const VolumeFrame& frame, int viewIndex = 0,
                  const Framebuffer* geometry = nullptr);
  void drawLightField(const LightFieldProjectionParams& projector, const ViewportPx& viewport,
                      const VolumeFrame& frame, int viewIndex,
                      const Framebuffer* geometry = nullptr);

  // The sample distance: stepVoxels × the smallest voxel spacing (the reference length of
  // the transfer function's opacities).
  double stepMm() const;

private:
  struct State;
  std::unique_ptr<State> state_;
};

} // namespace depthcue::renderer
