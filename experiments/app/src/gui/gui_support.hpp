#pragma once

// What the commands that open windows share: the Qt application on the machine's display,
// and the subject-window options from flags.

#include "depthcue/app/args.hpp"
#include "depthcue/gui/subject_window.hpp"

namespace depthcue::app {

// A QApplication on the real platform (xcb, wayland), made once per process. Fails with a
// usage error when there is no display to open windows on.
void ensureGuiApplication(const Args& args);

// Deletes the Qt application, if one was made (plots make an offscreen one), while the rest
// of the process is still alive; main() calls it through FrontEnds::closeWindowSystem.
void closeQtApplication();

// --screen NAME|INDEX, --light-field-view framelets|pilot, --eye X,Y,Z, --windowed.
gui::SubjectWindowOptions subjectWindowOptions(Args& args);

} // namespace depthcue::app
