cmake_minimum_required(VERSION 3.25)
project(depthcue VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(DepthcueTargets)
include(CheckModuleDependencies)

find_package(fmt REQUIRED)
find_package(Boost 1.74 REQUIRED)

enable_testing()

# Modules in dependency order; each folder defines depthcue::<folder>.
add_subdirectory(core)
foreach(module analysis results reports stimuli protocols renderer)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
add_subdirectory(experiments)
add_subdirectory(tests)

# The display-free modules must stay display-free (DESIGN.md: they build without a GPU).
depthcue_check_no_display_deps(analysis results reports stimuli protocols)
