# The depthcue command line. Command implementations live in src/*_command.cpp and are
# registered in src/command_list.cpp; a static library lets tests call them in-process.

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

find_package(Qt6 REQUIRED COMPONENTS Widgets Charts Svg)

file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM app_sources ${CMAKE_CURRENT_SOURCE_DIR}/src/main.cpp)
add_library(depthcue_app STATIC ${app_sources} ${version_cpp})
add_dependencies(depthcue_app depthcue_build_info)
add_library(depthcue::app ALIAS depthcue_app)
target_include_directories(depthcue_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(depthcue_app PUBLIC depthcue::core fmt::fmt Qt6::Widgets Qt6::Charts Qt6::Svg)
foreach(optional analysis results reports stimuli protocols renderer experiments gui)
  if(TARGET depthcue_${optional})
    target_link_libraries(depthcue_app PUBLIC depthcue::${optional})
  endif()
endforeach()
depthcue_set_warnings(depthcue_app)
# Benchmarks find the bundled display files in the source tree.
target_compile_definitions(depthcue_app PRIVATE DEPTHCUE_SOURCE_DIR_FOR_BENCH="${PROJECT_SOURCE_DIR}")

add_executable(depthcue src/main.cpp)
target_link_libraries(depthcue PRIVATE depthcue::app)
depthcue_set_warnings(depthcue)
# The binary lands at the top of the build tree so scripts find it in one place.
set_target_properties(depthcue PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
