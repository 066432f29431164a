# Header-only base shared by every module: the error hierarchy and build provenance.
add_library(depthcue_core INTERFACE)
add_library(depthcue::core ALIAS depthcue_core)
target_include_directories(depthcue_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
