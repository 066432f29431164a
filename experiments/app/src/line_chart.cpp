#include "depthcue/app/line_chart.hpp"

#include <cmath>
#include <fmt/format.h>

namespace depthcue::app {

LineChart distortionChart(const renderer::DistortionGrid& grid) {
  LineChart chart;
  chart.title = fmt::format("Fixed-viewer distortion at P = (y {:.0f} mm, z {:.0f} mm)",
                            grid.budget.usableHeightMm, grid.budget.depthMm);
  chart.xTitle = "viewer height y (mm)";
  chart.yTitle = "distortion angle ε (degrees)";
  for (std::size_t iz = 0; iz < grid.viewerZMm.size(); ++iz) {
    LineSeries series;
    series.name = fmt::format("z = {:.0f} mm", grid.viewerZMm[iz]);
    for (std::size_t iy = 0; iy < grid.viewerYMm.size(); ++iy) {
      series.x.push_back(grid.viewerYMm[iy]);
      series.y.push_back(grid.cell(iy, iz).angleRad * 180.0 / M_PI);
    }
    chart.series.push_back(std::move(series));
  }
  return chart;
}

LineChart pointSizeChart(const protocols::LightFieldDisplay& display, double maxDepthMm) {
  LineChart chart;
  chart.title = "Point size over depth";
  chart.xTitle = "depth z (mm; > 0 in front of the screen)";
  chart.yTitle = "point size s(z) (mm)";
  LineSeries series;
  series.name = "s(z) = s0 + 2|z| tan(Φ/2)";
  const int steps = 200;
  for (int i = 0; i <= steps; ++i) {
    const double z = -maxDepthMm + 2.0 * maxDepthMm * i / steps;
    series.x.push_back(z);
    series.y.push_back(renderer::pointSizeMm(display, z));
  }
  chart.series.push_back(std::move(series));
  return chart;
}

} // namespace depthcue::app
