#include "depthcue/renderer/light_field_simulator.hpp"

#include "depthcue/renderer/light_field_projection.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>
#include <numeric>
#include <vector>

namespace depthcue::renderer {

glm::dvec2 simulatedPixelCentreMm(const protocols::LightFieldDisplay& display,
                                  const SimulatorOptions& options, double column, double row) {
  return {-0.5 * display.screenWidthMm + (column + 0.5) * display.screenWidthMm / options.widthPx,
          0.5 * display.screenHeightMm - (row + 0.5) * display.screenHeightMm / options.heightPx};
}

ImageF simulateLightFieldView(const protocols::LightFieldDisplay& display,
                              std::span<const Image8> views, const glm::dvec3& eyeMm,
                              const SimulatorOptions& options) {
  const std::size_t count = display.projectors.size();
  if (views.size() != count) {
    throw InputError(
        fmt::format("simulator: {} views given for {} projectors", views.size(), count));
  }
  for (std::size_t p = 0; p < count; ++p) {
    const auto& projector = display.projectors[p];
    if (views[p].width != projector.widthPx || views[p].height != projector.heightPx ||
        views[p].channels != 4) {
      throw InputError(fmt::format("simulator: view {} is {}x{}x{}, projector {} is {}x{} RGBA", p,
                                   views[p].width, views[p].height, views[p].channels, p,
                                   projector.widthPx, projector.heightPx));
    }
  }
  if (eyeMm.z <= 0.0) {
    throw InputError(fmt::format("simulator: eye z {} mm is not in front of the screen", eyeMm.z));
  }
  std::vector<LightFieldProjectionParams> params;
  for (std::size_t p = 0; p < count; ++p) {
    params.push_back(lightFieldProjectionParams(display, static_cast<int>(p)));
  }
  // FWHM = Φ  →  σ = Φ / (2 √(2 ln 2)).
  const double sigma = display.angularSpreadRad / (2.0 * std::sqrt(2.0 * std::log(2.0)));
  const double cutoff = options.cutoffSigmas * sigma;
  const double norm = 1.0 / (sigma * std::sqrt(2.0 * M_PI));

  ImageF image(options.widthPx, options.heightPx, 4);
  std::vector<double> exitAngle(count);
  std::vector<std::size_t> order(count);
  struct Contribution {
    std::size_t projector;
    double weight;
  };
  std::vector<Contribution> contributions;
  // Projector selection depends only on the screen column (the vertical is diffused), so the
  // weights are found once per column and reused down it.
  for (int column = 0; column < options.widthPx; ++column) {
    const glm::dvec2 top = simulatedPixelCentreMm(display, options, column, 0);
    const double toEye = std::atan((eyeMm.x - top.x) / eyeMm.z);
    for (std::size_t p = 0; p < count; ++p) {
      const glm::dvec3& e = params[p].emitterMm;
      exitAngle[p] = std::atan((top.x - e.x) / (-e.z));
    }
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return exitAngle[a] < exitAngle[b]; });
    contributions.clear();
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t p = order[k];
      const double delta = exitAngle[p] - toEye;
      if (std::abs(delta) > cutoff) {
        continue;
      }
      // The angular interval this projector covers: half the gap to each neighbour; an end
      // projector mirrors its one gap.
      const double below = k > 0 ? exitAngle[p] - exitAngle[order[k - 1]] : -1.0;
      const double above = k + 1 < count ? exitAngle[order[k + 1]] - exitAngle[p] : -1.0;
      const double width = below < 0.0 ? above : above < 0.0 ? below : 0.5 * (below + above);
      contributions.push_back({p, norm * std::exp(-0.5 * delta * delta / (sigma * sigma)) * width});
    }
    for (int row = 0; row < options.heightPx; ++row) {
      const glm::dvec2 s = simulatedPixelCentreMm(display, options, column, row);
      double sum[4] = {0.0, 0.0, 0.0, 0.0};
      for (const Contribution& c : contributions) {
        const LightFieldProjection hit = projectLightField(params[c.projector], {s.x, s.y, 0.0});
        if (!insideRectangle(hit.ndc)) {
          continue;
        }
        const Image8& view = views[c.projector];
        const std::array<double, 4> rgba = sampleBilinear(
            view, 0.5 * (hit.ndc.x + 1.0) * view.width, 0.5 * (1.0 - hit.ndc.y) * view.height);
        for (int ch = 0; ch < 4; ++ch) {
          // Linear [0, 1], rounded to float as the views' values always were.
          sum[ch] += c.weight * static_cast<float>(rgba[static_cast<std::size_t>(ch)] / 255.0);
        }
      }
      for (int ch = 0; ch < 4; ++ch) {
        image.at(column, row, ch) = static_cast<float>(sum[ch]);
      }
    }
  }
  return image;
}

} // namespace depthcue::renderer
