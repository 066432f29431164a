#pragma once

// `depthcue analyze focus-stack SESSION.csv --photos DIR`: the focus-stack analysis
// (analysis/focus_stack.hpp) of a focus-squares session, as text, JSON, CSV or markdown.

#include "depthcue/analysis/focus_stack.hpp"
#include "depthcue/reports/format.hpp"
#include "depthcue/reports/json_layout.hpp"

#include <string>
#include <vector>

namespace depthcue::reports {

struct FocusStackPhoto {
  std::string file;
  double focusMm = 0.0;
  std::string focusSource; // "session" (the response entered) or "exif" (SubjectDistance)
};

struct FocusStackReport {
  std::string session;                 // the session CSV
  std::vector<FocusStackPhoto> photos; // in the session's row order
  std::vector<analysis::SquareOutline> squares;
  std::array<double, 3> cameraMm{0.0, 0.0, 0.0}; // where the squares were projected from
  analysis::FocusStackOptions options;
  analysis::FocusStackAnalysis analysis;
};

Json toJson(const FocusStackReport& report);
std::string render(const FocusStackReport& report, Format format);

} // namespace depthcue::reports
