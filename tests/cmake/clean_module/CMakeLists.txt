# The same shape without the OpenGL link: configuring it must succeed.
cmake_minimum_required(VERSION 3.25)
project(clean_module LANGUAGES NONE)
list(APPEND CMAKE_MODULE_PATH ${DEPTHCUE_CMAKE_DIR})
include(CheckModuleDependencies)
add_library(helper INTERFACE)
add_library(depthcue_analysis INTERFACE)
target_link_libraries(depthcue_analysis INTERFACE helper)
depthcue_check_no_display_deps(analysis)
