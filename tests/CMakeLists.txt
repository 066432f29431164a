find_package(Catch2 2.13 REQUIRED)
include(Catch)

# What every test executable shares (tests/support): one TempDir, messageOf(), the protocol
# builder for inline XML (ProtocolXml), running the `depthcue` binary. It links core only; the
# headers for a module above it (model_session.hpp: runModelSession(); session_fixtures.hpp;
# raycast_fixtures.hpp) are header-only, so a test executable links no module it does not test.
add_library(depthcue_test_support STATIC support/protocol_xml.cpp support/run_command.cpp)
target_link_libraries(depthcue_test_support PUBLIC Catch2::Catch2 depthcue::core)
target_include_directories(depthcue_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(depthcue_test_support PUBLIC
  DEPTHCUE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DEPTHCUE_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
  DEPTHCUE_TEST_IMAGE_FAILURE_DIR="${CMAKE_CURRENT_BINARY_DIR}/image-failures"
  DEPTHCUE_BINARY="$<TARGET_FILE:depthcue>")
depthcue_set_warnings(depthcue_test_support)

# Catch2's main, compiled once; it brings the support library with it.
add_library(depthcue_catch_main STATIC support/catch_main.cpp)
target_link_libraries(depthcue_catch_main PUBLIC depthcue_test_support)

# One executable per module folder under tests/. Catch tags choose the ctest tier:
# [gl] needs an EGL context, [gui] needs an X display (Xvfb); everything else is "cpu".
function(depthcue_add_module_tests module target)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  if(NOT sources)
    return()
  endif()
  set(exe depthcue_tests_${module})
  add_executable(${exe} ${sources})
  target_link_libraries(${exe} PRIVATE depthcue_catch_main ${target})
  depthcue_set_warnings(${exe})
  # The command-line tests run the real `depthcue` executable.
  if(module STREQUAL "app")
    add_dependencies(${exe} depthcue)
    # ... and a few of its private readers directly (focus_distance.hpp: EXIF bytes).
    target_include_directories(${exe} PRIVATE ${PROJECT_SOURCE_DIR}/experiments/app/src)
  endif()
  # One label per test: catch_discover_tests flattens a list value into the property pairs
  # (a second label would be read as a property name); the "module: " prefix names the module.
  # [needs-gui] tests check what the Qt parts do, [no-gui] ones what a build without them says.
  if(DEPTHCUE_BUILD_GUI)
    set(build_filter "~[no-gui]")
  else()
    set(build_filter "~[needs-gui]")
  endif()
  catch_discover_tests(${exe} TEST_SPEC "~[gl]~[gui]${build_filter}" TEST_PREFIX "${module}: "
    PROPERTIES LABELS cpu)
  # Discover a tier only where a source carries its tag, so no empty discovery warns.
  foreach(tier gl gui)
    set(tagged FALSE)
    foreach(source IN LISTS sources)
      file(STRINGS ${source} hits REGEX "\\[${tier}\\]")
      if(hits)
        set(tagged TRUE)
      endif()
    endforeach()
    if(tagged)
      # [gui] tests share one X display and type into whichever window has the keyboard:
      # they run one at a time.
      set(lock "")
      if(tier STREQUAL "gui")
        set(lock RESOURCE_LOCK x-display)
      endif()
      catch_discover_tests(${exe} TEST_SPEC "[${tier}]${build_filter}" TEST_PREFIX "${module}: "
        PROPERTIES LABELS ${tier} ${lock})
    endif()
  endforeach()
endfunction()

foreach(module analysis results reports stimuli protocols renderer experiments)
  if(TARGET depthcue_${module})
    depthcue_add_module_tests(${module} depthcue::${module})
  endif()
endforeach()
depthcue_add_module_tests(core depthcue::core)
# The protocols tests also check the private XML reader (line and column counting).
target_include_directories(depthcue_tests_protocols PRIVATE ${PROJECT_SOURCE_DIR}/protocols/src)
if(TARGET depthcue_gui)
  find_package(X11 REQUIRED COMPONENTS Xtst)
  depthcue_add_module_tests(gui depthcue::gui)
  # The [gui] tests type through the X server (XTEST), as a keyboard would.
  target_link_libraries(depthcue_tests_gui PRIVATE X11::X11 X11::Xtst)
  add_dependencies(depthcue_tests_gui depthcue) # command_test.cpp runs the binary
endif()
depthcue_add_module_tests(app depthcue::app)

# The configure-time dependency check itself: a leaky module fails configuration, a clean one
# passes.
foreach(case leaky_module clean_module)
  add_test(NAME "build: configuring ${case} runs the display-dependency check"
    COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/cmake/${case}
      -B ${CMAKE_CURRENT_BINARY_DIR}/cmake-check/${case}
      # The main build's generator: a machine with ninja need not have make.
      -G ${CMAKE_GENERATOR}
      -DDEPTHCUE_CMAKE_DIR=${PROJECT_SOURCE_DIR}/cmake)
  set_tests_properties("build: configuring ${case} runs the display-dependency check"
    PROPERTIES LABELS "cpu;build")
endforeach()
set_tests_properties("build: configuring leaky_module runs the display-dependency check"
  PROPERTIES WILL_FAIL FALSE PASS_REGULAR_EXPRESSION
  "depthcue::analysis must not link Qt, OpenGL, EGL or the renderer, but links[\n ]+'OpenGL::GL'")
