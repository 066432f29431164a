#pragma once

// What session, command-line and GUI tests share about session files: a scratch folder that
// holds `small.xml`, a small 60 Hz 2D monitor, so a protocol written next to it keeps the GL
// work of a test tiny; and a session file's rows without the columns a run cannot repeat.

#include "depthcue/results/session_writer.hpp"
#include "temp_files.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace depthcue::test {

// A scratch folder (TempDir) that holds `small.xml`: a monitor of widthPx × heightPx on a
// 531.36 × 298.89 mm screen viewed from 600 mm.
struct SmallMonitorDir : TempDir {
  explicit SmallMonitorDir(const std::string& name, int widthPx = 64, int heightPx = 36)
      : TempDir(name) {
    std::ofstream(path() / "small.xml")
        << "<depthcue-display version=\"1\" kind=\"monitor-2d\" name=\"small monitor\">\n"
           "  <screen widthMm=\"531.36\" heightMm=\"298.89\" widthPx=\""
        << widthPx << "\" heightPx=\"" << heightPx
        << "\" "
           "refreshHz=\"60\"/>\n"
           "  <viewing distanceMm=\"600\" projection=\"perspective\"/>\n"
           "</depthcue-display>\n";
  }
};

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

// The complete rows of a session file without the columns that hold wall-clock times
// (render_ms, started_utc): what an interrupted and resumed session must reproduce exactly.
inline std::vector<std::vector<std::string>> timelessRows(const std::filesystem::path& file) {
  return rowsWithout(file, {"render_ms", "started_utc"});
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
