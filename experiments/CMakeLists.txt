# The experiment framework (sessions, controllers, observers, adaptive procedures) as a
# library, and the command line on top of it.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src)
  depthcue_add_module(experiments DEPS depthcue::core depthcue::analysis depthcue::results
    depthcue::stimuli depthcue::protocols depthcue::renderer depthcue::reports fmt::fmt)
endif()
if(DEPTHCUE_BUILD_GUI)
  add_subdirectory(gui)
endif()
add_subdirectory(app)
