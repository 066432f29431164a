#include "depthcue/renderer/volume_display.hpp"

#include "framelet_tiles.hpp"

#include "depthcue/renderer/gl_context.hpp"
#include "depthcue/renderer/line_splitting.hpp"
#include "depthcue/renderer/projector_correction.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <functional>
#include <memory>
#include <optional>

namespace depthcue::renderer {

namespace {

// Float, so the geometry's colours reach the ray's compositing unrounded; the target rounds
// once, as it does for geometry drawn into it directly.
constexpr ColourFormat kGeometryLayerFormat = ColourFormat::Rgba32F;

// Draws one view's geometry into its `viewport` of `layer`: cleared to the background, then
// depth-tested, leaving the nearest surface's colour and depth for the rays.
void drawGeometryLayer(const Framebuffer& layer, const ViewportPx& viewport,
                       const glm::vec4& background, const std::function<void()>& draw) {
  layer.bindViewport(viewport.x, viewport.y, viewport.width, viewport.height);
  clearRect(background, viewport.x, viewport.y, viewport.width, viewport.height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  draw();
  glDisable(GL_DEPTH_TEST);
}

Image8 renderCameraImage8(VolumeRaycaster& raycaster, const CameraMatrices& camera, int w, int h,
                          const VolumeFrame& frame, const GeometryRenderer* geometry) {
  Framebuffer target(w, h);
  std::optional<Framebuffer> layer;
  if (geometry != nullptr) {
    layer.emplace(w, h, kGeometryLayerFormat);
    drawGeometryLayer(*layer, {0, 0, w, h}, frame.background,
                      [&] { geometry->drawCamera(camera.projection * camera.view); });
  }
  target.bind();
  clearRect(frame.background, 0, 0, w, h);
  raycaster.drawCamera(camera, {0, 0, w, h}, frame, 0, layer ? &*layer : nullptr);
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
                           const VolumeViewOptions& view, const GeometryRenderer* geometry) {
  const CameraMatrices camera = monitorCamera(display, view.orbit, view.clip);
  return renderCameraImage8(raycaster, camera, display.widthPx, display.heightPx, view.frame,
                            geometry);
}

StereoFrame renderVolumeStereo(VolumeRaycaster& raycaster,
                               const protocols::StereoMonitorDisplay& display,
                               const VolumeViewOptions& view, const GeometryRenderer* geometry) {
  const StereoCameras cameras = stereoCameras(display, view.orbit, view.clip);
  const int w = display.monitor.widthPx;
  const int h = display.monitor.heightPx;
  StereoFrame frame;
  frame.left = renderCameraImage8(raycaster, cameras.left, w, h, view.frame, geometry);
  frame.right = renderCameraImage8(raycaster, cameras.right, w, h, view.frame, geometry);
  frame.composed = composeStereo(frame.left, frame.right, display.output);
  return frame;
}

struct VolumeLightFieldRenderer::State {
  std::vector<LightFieldProjectionParams> projectors;
  std::vector<std::optional<CorrectionTable>> corrections;
  Framebuffer target;
  // The scene's geometry and the framelet-sized layer its views are drawn into, tile for tile
  // where the target has them; both null for a volume alone.
  std::unique_ptr<GeometryRenderer> geometry;
  std::unique_ptr<Framebuffer> geometryLayer;
  explicit State(const FrameletLayout& layout) : target(layout.widthPx, layout.heightPx) {}

  // Draws framelet f's views into the target.
  void drawFramelet(VolumeRaycaster& raycaster, const FrameletLayout& layout, int f,
                    const VolumeFrame& frame) const {
    drawFrameletTiles(target, layout, f, static_cast<int>(projectors.size()), frame.background,
                      [&](int p, const ViewportPx& tile) {
                        const auto& projector = projectors[static_cast<std::size_t>(p)];
                        if (geometry) {
                          drawGeometryLayer(*geometryLayer, tile, frame.background,
                                            [&] { geometry->drawLightField(projector); });
                          target.bindViewport(tile.x, tile.y, tile.width, tile.height);
                        }
                        raycaster.drawLightField(projector, tile, frame, p, geometryLayer.get());
                      });
  }
};

VolumeLightFieldRenderer::VolumeLightFieldRenderer(const protocols::LightFieldDisplay& display)
    : layout_(display.framelets) {
  checkFrameletLayout(layout_);
  state_ = std::make_unique<State>(layout_);
  ProjectorViews views = loadProjectorViews(display, layout_);
  state_->projectors = std::move(views.projectors);
  state_->corrections = std::move(views.corrections);
}

VolumeLightFieldRenderer::~VolumeLightFieldRenderer() = default;

void VolumeLightFieldRenderer::setGeometry(const stimuli::Scene& scene, double maxSplitErrorPx) {
  State& s = *state_;
  const double maxErrorMm = screenErrorMmFromPixels(s.projectors, maxSplitErrorPx);
  const GeometryMesh mesh = buildGeometryMesh(scene, lightFieldSegments(s.projectors, maxErrorMm));
  if (mesh.lineVertices.empty() && mesh.triangleVertices.empty()) {
    s.geometry.reset();
    s.geometryLayer.reset();
    return;
  }
  if (!s.geometry) {
    s.geometry = std::make_unique<GeometryRenderer>();
    s.geometryLayer =
        std::make_unique<Framebuffer>(s.target.width(), s.target.height(), kGeometryLayerFormat);
  }
  s.geometry->upload(mesh);
}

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
