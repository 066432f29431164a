#pragma once

// Figures as data: line charts that depthcue::plots draws with Qt Charts (PNG and SVG) — the
// study's display analytics and the adaptive tracks of `analyze --adaptive`. Kept free of Qt
// so the command line builds without it.

#include "depthcue/protocols/display_description.hpp"
#include "depthcue/renderer/display_analytics.hpp"

#include <string>
#include <vector>

namespace depthcue::app {

// How a series is drawn: a polyline, filled dots, hollow rings drawn around other points
// (reversals), or a shaded band between y and yHigh (an interval).
enum class SeriesStyle { Line, Dots, Rings, Band };

// A line chart: one series per entry, x and y in the units the axis titles name.
struct LineSeries {
  std::string name;
  std::vector<double> x;
  std::vector<double> y;
  SeriesStyle style = SeriesStyle::Line;
  std::vector<double> yHigh; // Band only: the upper edge (y is the lower)
  std::string color;         // "#rrggbb"; empty: the chart theme's next colour
  bool emphasised = false;   // Line only: drawn thick and dashed (an estimate over data)
};

struct LineChart {
  std::string title;
  std::string xTitle;
  std::string yTitle;
  std::vector<LineSeries> series;
  // Whether the y axis starts at 0 (magnitudes) or spans the data only (levels in log10).
  bool yFromZero = true;
};

// The study's figures: distortion angle ε (degrees) over viewer height, one curve per viewer
// distance; point size s(z) over depth.
LineChart distortionChart(const renderer::DistortionGrid& grid);
LineChart pointSizeChart(const protocols::LightFieldDisplay& display, double maxDepthMm);

} // namespace depthcue::app
