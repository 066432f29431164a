#include "depthcue/renderer/volume_display.hpp"

#include "depthcue/renderer/gl_context.hpp"
#include "depthcue/renderer/projector_correction.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <optional>

namespace depthcue::renderer {

namespace {

void clearRect(const glm::vec4& colour, int x, int y, int w, int h) {
  glEnable(GL_SCISSOR_TEST);
  glScissor(x, y, w, h);
  glClearColor(colour.r, colour.g, colour.b, colour.a);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
}

Image8 cropTopDown(const Image8& frame, int x, int y, int w, int h) {
  Image8 out(w, h, frame.channels);
  for (int row = 0; row < h; ++row) {
    std::copy_n(&frame.at(x, y + row, 0), static_cast<std::size_t>(w) * frame.channels,
                &out.at(0, row, 0));
  }
  return out;
}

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
    target.bind();
    clearRect({0, 0, 0, 1}, 0, 0, layout.frameWidthPx, layout.frameHeightPx);
    const int perFramelet = layout.viewsPerFramelet();
    for (int slot = 0; slot < perFramelet; ++slot) {
      const int p = f * perFramelet + slot;
      if (p >= static_cast<int>(projectors.size())) {
        break;
      }
      const int x = (slot % layout.viewColumns) * layout.viewWidthPx;
      const int yTop = layout.headerRows + (slot / layout.viewColumns) * layout.viewHeightPx;
      const int yGl = layout.frameHeightPx - yTop - layout.viewHeightPx;
      clearRect(frame.background, x, yGl, layout.viewWidthPx, layout.viewHeightPx);
      raycaster.drawLightField(projectors[static_cast<std::size_t>(p)],
                               {x, yGl, layout.viewWidthPx, layout.viewHeightPx}, frame, p);
    }
  }
};

VolumeLightFieldRenderer::VolumeLightFieldRenderer(const protocols::LightFieldDisplay& display)
    : layout_(frameletLayoutOf(display)) {
  layout_.validate();
  state_ = std::make_unique<State>(layout_);
  for (int p = 0; p < static_cast<int>(display.projectors.size()); ++p) {
    const auto params = lightFieldProjectionParams(display, p);
    if (params.widthPx != layout_.viewWidthPx || params.heightPx != layout_.viewHeightPx) {
      throw InputError(fmt::format("projector {} is {}x{} px, the framelet views {}x{}", p,
                                   params.widthPx, params.heightPx, layout_.viewWidthPx,
                                   layout_.viewHeightPx));
    }
    state_->projectors.push_back(params);
    const auto& table = display.projectors[static_cast<std::size_t>(p)].correctionTable;
    state_->corrections.push_back(
        table ? std::optional(loadCorrectionTable(*table, params.widthPx, params.heightPx))
              : std::nullopt);
  }
}

VolumeLightFieldRenderer::~VolumeLightFieldRenderer() = default;

int VolumeLightFieldRenderer::projectorCount() const {
  return static_cast<int>(state_->projectors.size());
}

void VolumeLightFieldRenderer::draw(VolumeRaycaster& raycaster, const VolumeFrame& frame) const {
  const int perFramelet = layout_.viewsPerFramelet();
  const int count = projectorCount();
  const int framelets = (count + perFramelet - 1) / perFramelet;
  for (int f = 0; f < framelets; ++f) {
    state_->drawFramelet(raycaster, layout_, f, frame);
  }
  glFinish();
}

LightFieldFrame VolumeLightFieldRenderer::render(VolumeRaycaster& raycaster,
                                                 const VolumeFrame& frame) const {
  const FrameletLayout& layout = layout_;
  const int perFramelet = layout.viewsPerFramelet();
  const int count = projectorCount();
  const int framelets = (count + perFramelet - 1) / perFramelet;
  LightFieldFrame out;
  out.views.resize(static_cast<std::size_t>(count));
  for (int f = 0; f < framelets; ++f) {
    state_->drawFramelet(raycaster, layout, f, frame);
    GlContext::checkErrors("volume light field rendering");
    const Image8 image = state_->target.readRgba8();
    for (int slot = 0; slot < perFramelet; ++slot) {
      const int p = f * perFramelet + slot;
      if (p >= count) {
        break;
      }
      const int x = (slot % layout.viewColumns) * layout.viewWidthPx;
      const int yTop = layout.headerRows + (slot / layout.viewColumns) * layout.viewHeightPx;
      Image8 view = cropTopDown(image, x, yTop, layout.viewWidthPx, layout.viewHeightPx);
      if (const auto& table = state_->corrections[static_cast<std::size_t>(p)]) {
        view = applyCorrection(view, *table);
      }
      out.views[static_cast<std::size_t>(p)] = std::move(view);
    }
  }
  out.framelets = packFramelets(out.views, layout);
  return out;
}

} // namespace depthcue::renderer
