#pragma once

// Plots of display analytics as PNG and SVG, drawn with Qt Charts offscreen (the application
// layer owns plotting; renderer/ only computes the numbers).

#include "depthcue/protocols/display_description.hpp"
#include "depthcue/renderer/display_analytics.hpp"

#include <filesystem>
#include <vector>

namespace depthcue::app {

// A line chart: one series per entry, x and y in the units the axis titles name.
struct LineSeries {
  std::string name;
  std::vector<double> x;
  std::vector<double> y;
};

struct LineChart {
  std::string title;
  std::string xTitle;
  std::string yTitle;
  std::vector<LineSeries> series;
};

// Writes `<stem>.png` (widthPx × heightPx) and `<stem>.svg` into `directory` (created if
// needed), each atomically; returns the two paths.
std::vector<std::filesystem::path> writeLineChart(const LineChart& chart,
                                                  const std::filesystem::path& directory,
                                                  const std::string& stem, int widthPx = 900,
                                                  int heightPx = 600);

// The study's figures: distortion angle ε (degrees) over viewer height, one curve per viewer
// distance; point size s(z) over depth.
LineChart distortionChart(const renderer::DistortionGrid& grid);
LineChart pointSizeChart(const protocols::LightFieldDisplay& display, double maxDepthMm);

} // namespace depthcue::app
