# Helpers shared by every module's CMakeLists.txt.

# Warnings for project code, errors unless DEPTHCUE_WERROR is OFF (a newer compiler's new
# warnings need not stop someone's build); third-party headers come in as SYSTEM includes.
function(depthcue_set_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
    -Wcast-align -Woverloaded-virtual -Wimplicit-fallthrough)
  if(DEPTHCUE_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# depthcue_add_module(<folder> [DEPS <targets>...])
# Builds depthcue_<folder> from <folder>/src/*.cpp with public headers in <folder>/include,
# aliased as depthcue::<folder>.
function(depthcue_add_module name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  if(NOT sources)
    # A module that is only headers so far.
    add_library(depthcue_${name} INTERFACE)
    add_library(depthcue::${name} ALIAS depthcue_${name})
    target_include_directories(depthcue_${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_link_libraries(depthcue_${name} INTERFACE ${ARG_DEPS})
    return()
  endif()
  add_library(depthcue_${name} STATIC ${sources})
  add_library(depthcue::${name} ALIAS depthcue_${name})
  target_include_directories(depthcue_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(depthcue_${name} PUBLIC ${ARG_DEPS})
  depthcue_set_warnings(depthcue_${name})
endfunction()
