#include "depthcue/renderer/display_renderer.hpp"

#include "framelet_tiles.hpp"

#include "depthcue/renderer/framebuffer.hpp"
#include "depthcue/renderer/gl_context.hpp"
#include "depthcue/renderer/line_splitting.hpp"
#include "depthcue/renderer/projector_correction.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace depthcue::renderer {

namespace {

void prepareDepth() {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
}

// Pixel (x, y) of `out` as the rounded mean of two pixels of `eye`: a half-width or
// half-height packing of the eye's image into its half of the frame.
void averageInto(Image8& out, int x, int y, const Image8& eye, glm::ivec2 a, glm::ivec2 b) {
  for (int c = 0; c < 4; ++c) {
    out.at(x, y, c) =
        static_cast<std::uint8_t>((eye.at(a.x, a.y, c) + eye.at(b.x, b.y, c) + 1) / 2);
  }
}

} // namespace

struct LightFieldRenderer::State {
  std::vector<LightFieldProjectionParams> projectors;
  std::vector<std::optional<CorrectionTable>> corrections;
  double maxErrorMm = 0.0;
  GeometryRenderer geometry;
  Framebuffer target; // framelet-sized or view-sized, after RenderOptions::lightFieldTarget

  State(const FrameletLayout& layout, LightFieldTarget kind)
      : target(kind == LightFieldTarget::FrameletTiles ? layout.widthPx : layout.viewWidthPx,
               kind == LightFieldTarget::FrameletTiles ? layout.heightPx : layout.viewHeightPx) {}
};

LightFieldRenderer::LightFieldRenderer(const protocols::LightFieldDisplay& display,
                                       const RenderOptions& options)
    : layout_(display.framelets), options_(options) {
  checkFrameletLayout(layout_);
  state_ = std::make_unique<State>(layout_, options.lightFieldTarget);
  ProjectorViews views = loadProjectorViews(display, layout_);
  state_->projectors = std::move(views.projectors);
  state_->corrections = std::move(views.corrections);
  state_->maxErrorMm = screenErrorMmFromPixels(state_->projectors, options.maxSplitErrorPx);
}

LightFieldRenderer::~LightFieldRenderer() = default;

void LightFieldRenderer::setScene(const stimuli::Scene& scene) {
  state_->geometry.upload(
      buildGeometryMesh(scene, lightFieldSegments(state_->projectors, state_->maxErrorMm)));
}

LightFieldFrame LightFieldRenderer::render() const {
  return options_.lightFieldTarget == LightFieldTarget::FrameletTiles ? renderFrameletTiles()
                                                                      : renderPerView();
}

LightFieldFrame LightFieldRenderer::renderPerView() const {
  const auto& projectors = state_->projectors;
  const Framebuffer& target = state_->target;
  LightFieldFrame frame;
  frame.views.reserve(projectors.size());
  for (std::size_t p = 0; p < projectors.size(); ++p) {
    target.bind();
    clearRect(options_.background, 0, 0, target.width(), target.height());
    prepareDepth();
    state_->geometry.drawLightField(projectors[p]);
    Image8 view = target.readRgba8();
    if (const auto& table = state_->corrections[p]) {
      view = applyCorrection(view, *table);
    }
    frame.views.push_back(std::move(view));
  }
  GlContext::checkErrors("light field rendering");
  frame.framelets = packFramelets(frame.views, layout_);
  return frame;
}

LightFieldFrame LightFieldRenderer::renderFrameletTiles() const {
  const FrameletLayout& layout = layout_;
  const auto& projectors = state_->projectors;
  const Framebuffer& target = state_->target;
  // Each view is drawn straight into its tile of a framelet-sized target; one readback per
  // framelet instead of one per projector.
  LightFieldFrame frame;
  frame.views.resize(projectors.size());
  const int count = static_cast<int>(projectors.size());
  const int perFramelet = layout.viewsPerFramelet();
  const int framelets = frameletCount(layout, count);
  for (int f = 0; f < framelets; ++f) {
    drawFrameletTiles(target, layout, f, count, options_.background,
                      [&](int p, const ViewportPx& tile) {
                        prepareDepth();
                        target.bindViewport(tile.x, tile.y, tile.width, tile.height);
                        state_->geometry.drawLightField(projectors[static_cast<std::size_t>(p)]);
                      });
    GlContext::checkErrors("light field rendering");
    // The read-back frame already holds the views in their tiles: the framelet is it plus
    // its header, with no repacking.
    Image8 image = target.readRgba8();
    cropFrameletViews(image, layout, f, state_->corrections, true, frame.views);
    FrameletHeader header{f, framelets, {}};
    for (int p = f * perFramelet; p < std::min(count, (f + 1) * perFramelet); ++p) {
      header.projectors.push_back(p);
    }
    encodeFrameletHeader(image, layout, header);
    frame.framelets.push_back(std::move(image));
  }
  return frame;
}

LightFieldFrame renderLightField(const protocols::LightFieldDisplay& display,
                                 const stimuli::Scene& scene, const RenderOptions& options) {
  LightFieldRenderer renderer(display, options);
  renderer.setScene(scene);
  return renderer.render();
}

struct CameraRenderer::State {
  GeometryRenderer geometry;
  Framebuffer target;

  State(int widthPx, int heightPx) : target(widthPx, heightPx) {}
};

CameraRenderer::CameraRenderer(int widthPx, int heightPx, const RenderOptions& options)
    : state_(std::make_unique<State>(widthPx, heightPx)), options_(options) {}

CameraRenderer::~CameraRenderer() = default;

void CameraRenderer::setScene(const stimuli::Scene& scene) {
  state_->geometry.upload(buildGeometryMesh(scene, straightSegments()));
}

Image8 CameraRenderer::draw(const glm::dmat4& viewProjection) const {
  const Framebuffer& target = state_->target;
  target.bind();
  clearRect(options_.background, 0, 0, target.width(), target.height());
  prepareDepth();
  state_->geometry.drawCamera(viewProjection);
  GlContext::checkErrors("camera rendering");
  return target.readRgba8();
}

Image8 CameraRenderer::renderMonitor(const protocols::MonitorDisplay& display) const {
  const CameraMatrices camera = monitorCamera(display, options_.orbit, options_.clip);
  return draw(camera.projection * camera.view);
}

StereoFrame CameraRenderer::renderStereo(const protocols::StereoMonitorDisplay& display) const {
  const StereoCameras cameras = stereoCameras(display, options_.orbit, options_.clip);
  StereoFrame frame;
  frame.left = draw(cameras.left.projection * cameras.left.view);
  frame.right = draw(cameras.right.projection * cameras.right.view);
  frame.composed = composeStereo(frame.left, frame.right, display.output);
  return frame;
}

Image8 renderMonitor(const protocols::MonitorDisplay& display, const stimuli::Scene& scene,
                     const RenderOptions& options) {
  CameraRenderer renderer(display.widthPx, display.heightPx, options);
  renderer.setScene(scene);
  return renderer.renderMonitor(display);
}

StereoFrame renderStereo(const protocols::StereoMonitorDisplay& display,
                         const stimuli::Scene& scene, const RenderOptions& options) {
  CameraRenderer renderer(display.monitor.widthPx, display.monitor.heightPx, options);
  renderer.setScene(scene);
  return renderer.renderStereo(display);
}

Image8 composeStereo(const Image8& left, const Image8& right, protocols::StereoOutput output) {
  if (left.width != right.width || left.height != right.height || left.channels != 4 ||
      right.channels != 4) {
    throw Error("stereo: the two eye images differ in size or are not RGBA");
  }
  const int w = left.width;
  const int h = left.height;
  Image8 out(w, h, 4);
  switch (output) {
  case protocols::StereoOutput::AnaglyphRedCyan:
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        out.at(x, y, 0) = left.at(x, y, 0);
        out.at(x, y, 1) = right.at(x, y, 1);
        out.at(x, y, 2) = right.at(x, y, 2);
        out.at(x, y, 3) = 255;
      }
    }
    break;
  case protocols::StereoOutput::SideBySide:
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const Image8& eye = x < w / 2 ? left : right;
        const int sx = 2 * (x < w / 2 ? x : x - w / 2);
        const int sx1 = std::min(sx + 1, w - 1);
        averageInto(out, x, y, eye, {sx, y}, {sx1, y});
      }
    }
    break;
  case protocols::StereoOutput::TopBottom:
    for (int y = 0; y < h; ++y) {
      const Image8& eye = y < h / 2 ? left : right;
      const int sy = 2 * (y < h / 2 ? y : y - h / 2);
      const int sy1 = std::min(sy + 1, h - 1);
      for (int x = 0; x < w; ++x) {
        averageInto(out, x, y, eye, {x, sy}, {x, sy1});
      }
    }
    break;
  case protocols::StereoOutput::RowInterleaved:
    for (int y = 0; y < h; ++y) {
      const Image8& eye = y % 2 == 0 ? left : right;
      std::copy_n(&eye.at(0, y, 0), static_cast<std::size_t>(w) * 4, &out.at(0, y, 0));
    }
    break;
  case protocols::StereoOutput::QuadBuffered:
    // One image cannot hold both eyes: the window sends them to two back buffers. Offscreen
    // renders (and images on disk) show the left eye.
    out = left;
    break;
  }
  return out;
}

} // namespace depthcue::renderer
