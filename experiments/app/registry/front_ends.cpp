#include "depthcue/app/front_ends.hpp"

#if DEPTHCUE_WITH_GUI
#include "front_ends_gui.hpp"
#include "gui_support.hpp"

#include "depthcue/plots/line_chart_writer.hpp"
#endif

namespace depthcue::app {

const FrontEnds& frontEnds() {
#if DEPTHCUE_WITH_GUI
  static const FrontEnds ends{makeSubjectWindowFrontEnd, plots::writeLineChart, readPhotoWithQt,
                              closeQtApplication};
#else
  static const FrontEnds ends{};
#endif
  return ends;
}

} // namespace depthcue::app
