cmake_minimum_required(VERSION 3.25)
project(depthcue VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Build options. The defaults build everything with warnings as errors, as CI does.
option(DEPTHCUE_WERROR "Treat compiler warnings in depthcue's own code as errors" ON)
option(DEPTHCUE_BUILD_TESTS "Build the test suite (tests/)" ON)
option(DEPTHCUE_BUILD_GUI
  "Build the Qt parts: subject window, console, plots (OFF: the command line needs no Qt)" ON)
option(DEPTHCUE_SANITIZE
  "Instrument everything with AddressSanitizer and UndefinedBehaviorSanitizer (a Debug tier)"
  OFF)
option(DEPTHCUE_FUZZ
  "Build the libFuzzer harnesses (tests/fuzz) with Clang, ASan and UBSan: a tree of its own"
  OFF)
if(DEPTHCUE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DEPTHCUE_FUZZ needs Clang (libFuzzer): configure with "
      "-DCMAKE_CXX_COMPILER=clang++ (found ${CMAKE_CXX_COMPILER_ID})")
  endif()
  # Every library instrumented for coverage-guided fuzzing; the harnesses link libFuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined
    -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(DEPTHCUE_SANITIZE)
  # Any undefined behaviour stops the test that hit it, as an ASan report does.
  # GCC's -Wmaybe-uninitialized is unreliable under the sanitizers' instrumentation (it
  # fires inside libstdc++'s std::function and std::regex); the Release tier keeps it.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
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
if(DEPTHCUE_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(DEPTHCUE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# The display-free modules must stay display-free (DESIGN.md: they build without a GPU).
depthcue_check_no_display_deps(analysis results reports stimuli protocols)
