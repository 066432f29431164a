# Display models and rendering. The display math (projection, cameras, analytics) is plain C++
# and needs no GL; the GL side (EGL context, shaders, framebuffers) links EGL and OpenGL.
find_package(glm REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(PNG REQUIRED)
depthcue_add_module(renderer DEPS depthcue::core depthcue::protocols depthcue::stimuli glm::glm fmt::fmt
  OpenGL::OpenGL OpenGL::EGL PNG::PNG)

# Shaders are files in shaders/, embedded into the library at build time.
set(embedded_shaders ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_shaders.cpp)
file(GLOB shader_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*)
add_custom_command(
  OUTPUT ${embedded_shaders}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/shaders
    -DOUTPUT=${embedded_shaders} -P ${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  DEPENDS ${shader_files} ${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  COMMENT "Embedding renderer shaders")
target_sources(depthcue_renderer PRIVATE ${embedded_shaders})
