#pragma once

// The study's figures of display analytics as data: line charts that depthcue::plots draws
// with Qt Charts (PNG and SVG). Kept free of Qt so the command line builds without it.

#include "depthcue/protocols/display_description.hpp"
#include "depthcue/renderer/display_analytics.hpp"

#include <string>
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

// The study's figures: distortion angle ε (degrees) over viewer height, one curve per viewer
// distance; point size s(z) over depth.
LineChart distortionChart(const renderer::DistortionGrid& grid);
LineChart pointSizeChart(const protocols::LightFieldDisplay& display, double maxDepthMm);

} // namespace depthcue::app
