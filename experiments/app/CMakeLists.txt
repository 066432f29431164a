# The depthcue command line, in three pieces:
#   depthcue_app     every command's flags and printing, no Qt (src/*.cpp);
#   depthcue_app_gui the commands and front ends that open windows (src/gui/*.cpp), and
#   depthcue_plots   Qt Charts figures (plots/), both only with DEPTHCUE_BUILD_GUI;
# and the executable, whose registry (registry/*.cpp) lists what this build has.

# Build provenance: regenerated at every build so the git SHA never goes stale.
set(version_cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/build_info.cpp)
add_custom_target(depthcue_build_info
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DOUTPUT=${version_cpp}
    -DVERSION=${PROJECT_VERSION}
    -P ${PROJECT_SOURCE_DIR}/cmake/WriteBuildInfo.cmake
  BYPRODUCTS ${version_cpp}
  COMMENT "Recording depthcue version and git SHA")

file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM app_sources ${CMAKE_CURRENT_SOURCE_DIR}/src/main.cpp)
add_library(depthcue_app STATIC ${app_sources} ${version_cpp})
add_dependencies(depthcue_app depthcue_build_info)
add_library(depthcue::app ALIAS depthcue_app)
target_include_directories(depthcue_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(depthcue_app PUBLIC depthcue::core fmt::fmt)
foreach(module analysis results reports stimuli protocols renderer experiments)
  if(TARGET depthcue_${module})
    target_link_libraries(depthcue_app PUBLIC depthcue::${module})
  endif()
endforeach()
depthcue_set_warnings(depthcue_app)

set(registry_sources registry/command_list.cpp registry/benchmark_list.cpp
  registry/front_ends.cpp)
add_executable(depthcue src/main.cpp ${registry_sources})
target_include_directories(depthcue PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(depthcue PRIVATE depthcue::app)
depthcue_set_warnings(depthcue)
# The binary lands at the top of the build tree so scripts find it in one place.
set_target_properties(depthcue PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

if(DEPTHCUE_BUILD_GUI)
  find_package(Qt6 REQUIRED COMPONENTS Widgets Charts Svg)
  add_library(depthcue_plots STATIC plots/line_chart_writer.cpp)
  add_library(depthcue::plots ALIAS depthcue_plots)
  target_include_directories(depthcue_plots PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/plots/include)
  target_link_libraries(depthcue_plots PUBLIC depthcue::app Qt6::Widgets Qt6::Charts Qt6::Svg)
  depthcue_set_warnings(depthcue_plots)

  file(GLOB app_gui_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/gui/*.cpp)
  add_library(depthcue_app_gui STATIC ${app_gui_sources})
  add_library(depthcue::app_gui ALIAS depthcue_app_gui)
  target_include_directories(depthcue_app_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src/gui
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(depthcue_app_gui PUBLIC depthcue::app depthcue::gui Qt6::Widgets)
  depthcue_set_warnings(depthcue_app_gui)

  target_link_libraries(depthcue PRIVATE depthcue::app_gui depthcue::plots)
  target_compile_definitions(depthcue PRIVATE DEPTHCUE_WITH_GUI=1)
else()
  target_compile_definitions(depthcue PRIVATE DEPTHCUE_WITH_GUI=0)
endif()

# The command line core must build without Qt (DEPTHCUE_BUILD_GUI=OFF builds it alone).
depthcue_check_no_qt(depthcue_app)
