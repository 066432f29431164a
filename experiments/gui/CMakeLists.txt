# The Qt side of depthcue: the subject window (a Presenter on a real screen), the session
# driver that steps a SessionRunner from Qt's event loop, keyboard and mouse answers, and the
# experimenter console.
find_package(Qt6 REQUIRED COMPONENTS Gui OpenGL Widgets)
depthcue_add_module(gui DEPS depthcue::experiments depthcue::reports depthcue::results
  Qt6::Gui Qt6::OpenGL Qt6::Widgets fmt::fmt)
set_target_properties(depthcue_gui PROPERTIES AUTOMOC ON)
# moc reads the Q_OBJECT headers only when they are among the target's sources.
file(GLOB gui_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/depthcue/gui/*.hpp)
target_sources(depthcue_gui PRIVATE ${gui_headers})
