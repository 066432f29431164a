# A project whose display-free module links OpenGL through another target: configuring it
# must fail with the dependency check's message (tests/CMakeLists.txt runs this).
cmake_minimum_required(VERSION 3.25)
project(leaky_module LANGUAGES NONE)
list(APPEND CMAKE_MODULE_PATH ${DEPTHCUE_CMAKE_DIR})
include(CheckModuleDependencies)
add_library(OpenGL::GL INTERFACE IMPORTED)
add_library(helper INTERFACE)
target_link_libraries(helper INTERFACE OpenGL::GL)
add_library(depthcue_analysis INTERFACE)
target_link_libraries(depthcue_analysis INTERFACE helper)
add_library(depthcue_results INTERFACE)
depthcue_check_no_display_deps(analysis results)
