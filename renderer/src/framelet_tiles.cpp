#include "framelet_tiles.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/renderer/gl.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace depthcue::renderer {

ProjectorViews loadProjectorViews(const protocols::LightFieldDisplay& display,
                                  const FrameletLayout& layout) {
  ProjectorViews out;
  for (int p = 0; p < static_cast<int>(display.projectors.size()); ++p) {
    const auto params = lightFieldProjectionParams(display, p);
    if (params.widthPx != layout.viewWidthPx || params.heightPx != layout.viewHeightPx) {
      throw InputError(fmt::format("projector {} is {}x{} px, the framelet views {}x{}", p,
                                   params.widthPx, params.heightPx, layout.viewWidthPx,
                                   layout.viewHeightPx));
    }
    out.projectors.push_back(params);
    const auto& table = display.projectors[static_cast<std::size_t>(p)].correctionTable;
    out.corrections.push_back(
        table ? std::optional(loadCorrectionTable(*table, params.widthPx, params.heightPx))
              : std::nullopt);
  }
  return out;
}

void clearRect(const glm::vec4& colour, int x, int y, int w, int h) {
  glEnable(GL_SCISSOR_TEST);
  glScissor(x, y, w, h);
  glClearColor(colour.r, colour.g, colour.b, colour.a);
  glClearDepth(1.0);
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

int frameletCount(const FrameletLayout& layout, int projectorCount) {
  const int perFramelet = layout.viewsPerFramelet();
  return (projectorCount + perFramelet - 1) / perFramelet;
}

void drawFrameletTiles(const Framebuffer& target, const FrameletLayout& layout, int f,
                       int projectorCount, const glm::vec4& background,
                       const std::function<void(int, const ViewportPx&)>& draw) {
  target.bind();
  clearRect({0, 0, 0, 1}, 0, 0, layout.widthPx, layout.heightPx);
  const int perFramelet = layout.viewsPerFramelet();
  for (int slot = 0; slot < perFramelet; ++slot) {
    const int p = f * perFramelet + slot;
    if (p >= projectorCount) {
      break;
    }
    const FrameletLayout::TileOrigin tile = layout.tileOrigin(slot);
    const int yGl = layout.heightPx - tile.yTop - layout.viewHeightPx;
    clearRect(background, tile.x, yGl, layout.viewWidthPx, layout.viewHeightPx);
    draw(p, {tile.x, yGl, layout.viewWidthPx, layout.viewHeightPx});
  }
}

void cropFrameletViews(Image8& image, const FrameletLayout& layout, int f,
                       const std::vector<std::optional<CorrectionTable>>& corrections,
                       bool writeBack, std::vector<Image8>& views) {
  const int perFramelet = layout.viewsPerFramelet();
  for (int slot = 0; slot < perFramelet; ++slot) {
    const int p = f * perFramelet + slot;
    if (p >= static_cast<int>(corrections.size())) {
      break;
    }
    const FrameletLayout::TileOrigin tile = layout.tileOrigin(slot);
    Image8 view = cropTopDown(image, tile.x, tile.yTop, layout.viewWidthPx, layout.viewHeightPx);
    if (const auto& table = corrections[static_cast<std::size_t>(p)]) {
      view = applyCorrection(view, *table);
      if (writeBack) {
        for (int row = 0; row < view.height; ++row) {
          std::copy_n(&view.at(0, row, 0), static_cast<std::size_t>(view.width) * 4,
                      &image.at(tile.x, tile.yTop + row, 0));
        }
      }
    }
    views[static_cast<std::size_t>(p)] = std::move(view);
  }
}

} // namespace depthcue::renderer
