#pragma once

// The parts of the command line that need Qt (the subject window, plots), reached through
// these hooks so that the command-line core (depthcue::app) builds and runs without Qt when
// DEPTHCUE_BUILD_GUI is OFF. The executable's registry (registry/front_ends.cpp) fills them
// in from depthcue::app_gui and depthcue::plots, or leaves them empty.

#include "depthcue/analysis/focus_stack.hpp"
#include "depthcue/app/command.hpp"
#include "depthcue/app/line_chart.hpp"
#include "depthcue/experiments/controller.hpp"
#include "depthcue/experiments/session.hpp"
#include "depthcue/protocols/protocol.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace depthcue::app {

// `depthcue run --observer human`: a person at the subject window.
class HumanSessionFrontEnd {
public:
  virtual ~HumanSessionFrontEnd() = default;
  // Reads the window's flags (--screen, --light-field-view, --eye, --windowed) before
  // Args::finish() checks that no flag is left unread.
  virtual void readOptions(Args& args) = 0;
  // Runs the session in the window until it ends; returns the exit code.
  virtual int run(Args& args, const protocols::Protocol& protocol,
                  const experiments::Controller& controller,
                  const experiments::SessionOptions& options, Streams& io) = 0;
};

// Writes `<stem>.png` and `<stem>.svg` of a chart into a folder; returns their paths.
using ChartWriter = std::vector<std::filesystem::path> (*)(const LineChart& chart,
                                                           const std::filesystem::path& directory,
                                                           const std::string& stem, int widthPx,
                                                           int heightPx);

// Reads a photo (JPEG, TIFF, PNG) as grey values in [0, 1] (Qt's image reader); throws IoError
// or InputError naming the file.
using PhotoReader = analysis::GreyImage (*)(const std::filesystem::path& path);

struct FrontEnds {
  // Null when this depthcue was built without its GUI.
  std::unique_ptr<HumanSessionFrontEnd> (*humanSession)() = nullptr;
  ChartWriter writeChart = nullptr;
  PhotoReader readPhoto = nullptr;
  // Tears down what the window system parts set up (Qt's application object) while the
  // process is still whole; main() calls it last.
  void (*closeWindowSystem)() = nullptr;
};

// This build's front ends (registry/front_ends.cpp).
const FrontEnds& frontEnds();

// The one message for a feature this build lacks: "<what> needs the GUI, and this depthcue
// was built without it (DEPTHCUE_BUILD_GUI=OFF)".
std::string builtWithoutGui(const std::string& what);

} // namespace depthcue::app
