#pragma once

// A scratch directory for session and CLI tests (tests/app/render_command_test.cpp,
// run_command_test.cpp, tests/experiments/session_test.cpp) that holds `small.xml`, a small
// 60 Hz 2D monitor, so a protocol written next to it keeps the GL work of a test tiny; and
// timelessRows(), a session file's rows without its wall-clock columns.

#include "depthcue/results/session_writer.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace depthcue::test {

struct SmallMonitorDir {
  std::filesystem::path path;

  // <temp>/depthcue-<prefix>-<name>-<pid>, emptied first; the monitor is widthPx × heightPx
  // on a 531.36 × 298.89 mm screen viewed from 600 mm.
  SmallMonitorDir(const std::string& prefix, const std::string& name, int widthPx = 64,
                  int heightPx = 36) {
    path = std::filesystem::temp_directory_path() /
           ("depthcue-" + prefix + "-" + name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
    std::ofstream(path / "small.xml")
        << "<depthcue-display version=\"1\" kind=\"monitor-2d\" name=\"small monitor\">\n"
           "  <screen widthMm=\"531.36\" heightMm=\"298.89\" widthPx=\""
        << widthPx << "\" heightPx=\"" << heightPx
        << "\" "
           "refreshHz=\"60\"/>\n"
           "  <viewing distanceMm=\"600\" projection=\"perspective\"/>\n"
           "</depthcue-display>\n";
  }
  ~SmallMonitorDir() { std::filesystem::remove_all(path); }
  SmallMonitorDir(const SmallMonitorDir&) = delete;
  SmallMonitorDir& operator=(const SmallMonitorDir&) = delete;
};

// The complete rows of a session file without the columns that hold wall-clock times
// (render_ms, started_utc): what an interrupted and resumed session must reproduce exactly.
inline std::vector<std::vector<std::string>> timelessRows(const std::filesystem::path& file) {
  const results::SessionFileContents contents = results::readSessionFile(file);
  std::vector<std::vector<std::string>> rows;
  for (const auto& row : contents.rows) {
    std::vector<std::string> kept;
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (contents.header[i] != "render_ms" && contents.header[i] != "started_utc") {
        kept.push_back(row[i]);
      }
    }
    rows.push_back(kept);
  }
  return rows;
}

// The complete rows of a session file without `dropped` columns (e.g. the timing columns a
// person's session measures and a headless one leaves empty).
inline std::vector<std::vector<std::string>> rowsWithout(const std::filesystem::path& file,
                                                         const std::vector<std::string>& dropped) {
  const results::SessionFileContents contents = results::readSessionFile(file);
  std::vector<std::vector<std::string>> rows;
  for (const auto& row : contents.rows) {
    std::vector<std::string> kept;
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (std::find(dropped.begin(), dropped.end(), contents.header[i]) == dropped.end()) {
        kept.push_back(row[i]);
      }
    }
    rows.push_back(kept);
  }
  return rows;
}

// What a session on a real screen measures and a headless one cannot: its answers' and flips'
// times, and the wall clock.
inline const std::vector<std::string>& measuredColumns() {
  static const std::vector<std::string> columns = {
      "reaction_time_ms", "frames_dropped",  "onset_s",   "response_s",
      "flip_times_ms",    "early_responses", "render_ms", "started_utc"};
  return columns;
}

} // namespace depthcue::test
