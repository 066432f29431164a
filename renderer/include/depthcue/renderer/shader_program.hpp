#pragma once

// GLSL programs built from the shader files in renderer/shaders/, which are embedded into the
// binary at build time. Setting DEPTHCUE_SHADER_DIR to that folder reads them from disk
// instead, so shader edits need no rebuild during development.
//
// A shader file may pull in a shared snippet with a line `#include "name.glsl"` (resolved
// from the same set of files, each at most once), so the CPU math and the GLSL that mirrors
// it live in one place per concept.

#include "depthcue/core/error.hpp"
#include "depthcue/renderer/gl.hpp"

#include <cstddef>
#include <functional>
#include <initializer_list>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace depthcue::renderer {

// A shader that fails to compile or link, or a required uniform it lacks.
class ShaderError : public Error {
public:
  using Error::Error;
};

// Source of one shader file with its #include lines resolved.
std::string shaderSource(std::string_view fileName);
// Names of every embedded shader file.
std::vector<std::string> embeddedShaderNames();

// Compiles one stage; throws ShaderError "shader NAME failed to compile: LOG".
GLuint compileShader(GLenum stage, const std::string& source, std::string_view name);
// Links the compiled `shaders` into a program and deletes them, linked or not; throws
// ShaderError "program LABEL failed to link: LOG".
GLuint linkProgram(const std::vector<GLuint>& shaders, std::string_view label);

class ShaderProgram {
public:
  // Compiles and links the named files (the stage comes from the extension: .vert, .frag,
  // .geom, .comp) and looks up `uniforms`; a uniform the linked program lacks is an error
  // naming it, so a misspelt or optimised-away uniform is caught at start-up.
  ShaderProgram(std::initializer_list<std::string_view> files,
                std::initializer_list<std::string_view> uniforms);
  ~ShaderProgram();
  ShaderProgram(ShaderProgram&& other) noexcept;
  ShaderProgram& operator=(ShaderProgram&& other) noexcept;
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  GLuint id() const { return program_; }
  void use() const { glUseProgram(program_); }
  // Location of a uniform declared at construction.
  GLint uniform(std::string_view name) const;

private:
  // Transparent hash and equality: uniform(string_view) looks names up without building a
  // std::string per call (the geometry renderer asks three times per projector per frame).
  struct NameHash {
    using is_transparent = void;
    std::size_t operator()(std::string_view name) const noexcept {
      return std::hash<std::string_view>{}(name);
    }
  };
  GLuint program_ = 0;
  std::string label_;
  std::unordered_map<std::string, GLint, NameHash, std::equal_to<>> uniforms_;
};

} // namespace depthcue::renderer
