#pragma once

// Line charts drawn with Qt Charts offscreen: the one piece of plotting that needs Qt, in a
// target of its own (depthcue::plots) so that the command line core needs no Qt at all.

#include "depthcue/app/line_chart.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace depthcue::plots {

// Writes `<stem>.png` (widthPx × heightPx) and `<stem>.svg` into `directory` (created if
// needed), each atomically; returns the two paths.
std::vector<std::filesystem::path> writeLineChart(const app::LineChart& chart,
                                                  const std::filesystem::path& directory,
                                                  const std::string& stem, int widthPx,
                                                  int heightPx);

} // namespace depthcue::plots
