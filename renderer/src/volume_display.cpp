#include "depthcue/renderer/volume_display.hpp"

#include "framelet_tiles.hpp"

#include "depthcue/renderer/gl_context.hpp"
#include "depthcue/renderer/projector_correction.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <optional>

namespace depthcue::renderer {

namespace {

Image8 renderCameraImage8(VolumeRaycaster& raycaster, const CameraMatrices& camera, int w, int h,
                          const VolumeFrame& frame) {
  Framebuffer target(w, h);
  target.bind();
  clearRect(frame.background, 0, 0, w, h);
  raycaster.drawCamera(camera, {0, 0, w, h}, frame, 0);
  GlContext::checkErrors("volume camera rendering");
  return target.readRgba8();
}

} // namespace

ImageF renderVolumeCamera(VolumeRaycaster& raycaster, const CameraMatrices& camera, int width,
                          int height, ColourFormat format, const VolumeFrame& frame) {
  Framebuffer target(width, height, format);
  target.bind();
  clearRect(frame.background, 0, 0, width, height);
  raycaster.drawCamera(camera, {0, 0, width, height}, frame, 0);
  GlContext::checkErrors("volume camera rendering");
  return target.readRgbaFloat();
}

Image8 renderVolumeMonitor(VolumeRaycaster& raycaster, const protocols::MonitorDisplay& display,
                           const VolumeViewOptions& view) {
  const CameraMatrices camera = monitorCamera(display, view.orbit, view.clip);
  return renderCameraImage8(raycaster, camera, display.widthPx, display.heightPx, view.frame);
}

StereoFrame renderVolumeStereo(VolumeRaycaster& raycaster,
                               const protocols::StereoMonitorDisplay& display,
                               const VolumeViewOptions& view) {
  const StereoCameras cameras = stereoCameras(display, view.orbit, view.clip);
  const int w = display.monitor.widthPx;
  const int h = display.monitor.heightPx;
  StereoFrame frame;
  frame.left = renderCameraImage8(raycaster, cameras.left, w, h, view.frame);
  frame.right = renderCameraImage8(raycaster, cameras.right, w, h, view.frame);
  frame.composed = composeStereo(frame.left, frame.right, display.output);
  return frame;
}

struct VolumeLightFieldRenderer::State {
  std::vector<LightFieldProjectionParams> projectors;
  std::vector<std::optional<CorrectionTable>> corrections;
  Framebuffer target;
  explicit State(const FrameletLayout& layout)
      : target(layout.frameWidthPx, layout.frameHeightPx) {}

  // Draws framelet f's views into the target.
  void drawFramelet(VolumeRaycaster& raycaster, const FrameletLayout& layout, int f,
                    const VolumeFrame& frame) const {
    drawFrameletTiles(target, layout, f, static_cast<int>(projectors.size()), frame.background,
                      [&](int p, const ViewportPx& tile) {
                        raycaster.drawLightField(projectors[static_cast<std::size_t>(p)], tile,
                                                 frame, p);
                      });
  }
};

VolumeLightFieldRenderer::VolumeLightFieldRenderer(const protocols::LightFieldDisplay& display)
    : layout_(frameletLayoutOf(display)) {
  layout_.validate();
  state_ = std::make_unique<State>(layout_);
  ProjectorViews views = loadProjectorViews(display, layout_);
  state_->projectors = std::move(views.projectors);
  state_->corrections = std::move(views.corrections);
}

VolumeLightFieldRenderer::~VolumeLightFieldRenderer() = default;

int VolumeLightFieldRenderer::projectorCount() const {
  return static_cast<int>(state_->projectors.size());
}

void VolumeLightFieldRenderer::draw(VolumeRaycaster& raycaster, const VolumeFrame& frame) const {
  const int framelets = frameletCount(layout_, projectorCount());
  for (int f = 0; f < framelets; ++f) {
    state_->drawFramelet(raycaster, layout_, f, frame);
  }
  glFinish();
}

LightFieldFrame VolumeLightFieldRenderer::render(VolumeRaycaster& raycaster,
                                                 const VolumeFrame& frame) const {
  const FrameletLayout& layout = layout_;
  const int count = projectorCount();
  const int framelets = frameletCount(layout, count);
  LightFieldFrame out;
  out.views.resize(static_cast<std::size_t>(count));
  for (int f = 0; f < framelets; ++f) {
    state_->drawFramelet(raycaster, layout, f, frame);
    GlContext::checkErrors("volume light field rendering");
    Image8 image = state_->target.readRgba8();
    cropFrameletViews(image, layout, f, state_->corrections, false, out.views);
  }
  out.framelets = packFramelets(out.views, layout);
  return out;
}

} // namespace depthcue::renderer
