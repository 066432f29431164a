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
// (reversals), a shaded band between y and yHigh (an interval), or one vertical bar from y
// to yHigh at each x (confidence intervals of means).
enum class SeriesStyle { Line, Dots, Rings, Band, ErrorBars };

// A line chart: one series per entry, x and y in the units the axis titles name.
struct LineSeries {
  std::string name;
  std::vector<double> x;
  std::vector<double> y;
  SeriesStyle style = SeriesStyle::Line;
  std::vector<double> yHigh;      // Band only: the upper edge (y is the lower)
  std::string color;              // "#rrggbb"; empty: the chart theme's next colour
  bool emphasised = false;        // Line only: drawn thick and dashed (an estimate over data)
  std::vector<double> sizes = {}; // Dots only: each point's diameter in pixels (empty: 9)
  bool inLegend = true;           // false: drawn, but not listed (one of many alike)
  double widthPx = 0.0;           // Line and ErrorBars: the pen's width (0: the default)
};

struct LineChart {
  std::string title;
  std::string xTitle;
  std::string yTitle;
  std::vector<LineSeries> series;
  // Whether the y axis starts at 0 (magnitudes) or spans the data only (levels in log10).
  bool yFromZero = true;
  // Categorical x: label i names x = i + 1 (factor levels), instead of a numeric axis.
  std::vector<std::string> xLabels = {};
  // A fixed y range [yLow, yHigh] where yLow < yHigh (proportions: 0 to 1).
  double yLow = 0.0, yHigh = 0.0;
};

// The study's figures: distortion angle ε (degrees) over viewer height, one curve per viewer
// distance; point size s(z) over depth.
LineChart distortionChart(const renderer::DistortionGrid& grid);
LineChart pointSizeChart(const protocols::LightFieldDisplay& display, double maxDepthMm);

} // namespace depthcue::app
