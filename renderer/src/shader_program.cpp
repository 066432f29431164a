#include "depthcue/renderer/shader_program.hpp"

#include <algorithm>
#include <cstdlib>
#include <fmt/format.h>
#include <fstream>
#include <set>
#include <sstream>
#include <utility>

namespace depthcue::renderer {

// Generated at build time from renderer/shaders/ (cmake/EmbedShaders.cmake).
namespace embedded {
const std::unordered_map<std::string, std::string_view>& shaderFiles();
}

namespace {

std::string rawSource(std::string_view fileName) {
  if (const char* dir = std::getenv("DEPTHCUE_SHADER_DIR"); dir != nullptr && *dir != '\0') {
    const std::string path = fmt::format("{}/{}", dir, fileName);
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      throw ShaderError(fmt::format("{}: cannot read shader (DEPTHCUE_SHADER_DIR is set)", path));
    }
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }
  const auto& files = embedded::shaderFiles();
  const auto it = files.find(std::string(fileName));
  if (it == files.end()) {
    throw ShaderError(fmt::format("shader '{}' is not among the embedded shaders", fileName));
  }
  return std::string(it->second);
}

void resolveIncludes(std::string_view fileName, std::set<std::string>& included, std::string& out) {
  std::istringstream lines(rawSource(fileName));
  int lineNumber = 0;
  for (std::string line; std::getline(lines, line);) {
    ++lineNumber;
    const auto first = line.find_first_not_of(" \t");
    if (first != std::string::npos && line.compare(first, 8, "#include") == 0) {
      const auto open = line.find('"', first);
      const auto close = open == std::string::npos ? open : line.find('"', open + 1);
      if (close == std::string::npos) {
        throw ShaderError(fmt::format("{}:{}: malformed #include", fileName, lineNumber));
      }
      const std::string name = line.substr(open + 1, close - open - 1);
      if (included.insert(name).second) {
        resolveIncludes(name, included, out);
      }
      continue;
    }
    out += line;
    out += '\n';
  }
}

GLenum stageOf(std::string_view fileName) {
  if (fileName.ends_with(".vert")) {
    return GL_VERTEX_SHADER;
  }
  if (fileName.ends_with(".frag")) {
    return GL_FRAGMENT_SHADER;
  }
  if (fileName.ends_with(".geom")) {
    return GL_GEOMETRY_SHADER;
  }
  if (fileName.ends_with(".comp")) {
    return GL_COMPUTE_SHADER;
  }
  throw ShaderError(
      fmt::format("shader '{}': unknown stage (use .vert .frag .geom .comp)", fileName));
}

// The compiler's or linker's log of a shader or program.
std::string infoLog(GLuint object, bool program) {
  GLint length = 0;
  program ? glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length)
          : glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
  program ? glGetProgramInfoLog(object, length, nullptr, log.data())
          : glGetShaderInfoLog(object, length, nullptr, log.data());
  return log.c_str();
}

// Throws ShaderError "`what`: LOG", deleting the shader or program, unless it compiled or
// linked.
void requireBuilt(GLuint object, bool program, const std::string& what) {
  GLint ok = GL_FALSE;
  program ? glGetProgramiv(object, GL_LINK_STATUS, &ok)
          : glGetShaderiv(object, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = infoLog(object, program);
    program ? glDeleteProgram(object) : glDeleteShader(object);
    throw ShaderError(fmt::format("{}: {}", what, log));
  }
}

} // namespace

std::string shaderSource(std::string_view fileName) {
  std::set<std::string> included{std::string(fileName)};
  std::string out;
  resolveIncludes(fileName, included, out);
  return out;
}

std::vector<std::string> embeddedShaderNames() {
  std::vector<std::string> names;
  for (const auto& [name, source] : embedded::shaderFiles()) {
    names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

GLuint compileShader(GLenum stage, const std::string& source, std::string_view name) {
  const GLuint shader = glCreateShader(stage);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  requireBuilt(shader, false, fmt::format("shader {} failed to compile", name));
  return shader;
}

GLuint linkProgram(const std::vector<GLuint>& shaders, std::string_view label) {
  const GLuint program = glCreateProgram();
  for (GLuint s : shaders) {
    glAttachShader(program, s);
  }
  glLinkProgram(program);
  for (GLuint s : shaders) {
    glDetachShader(program, s);
    glDeleteShader(s);
  }
  requireBuilt(program, true, fmt::format("program {} failed to link", label));
  return program;
}

ShaderProgram::ShaderProgram(std::initializer_list<std::string_view> files,
                             std::initializer_list<std::string_view> uniforms) {
  for (std::string_view f : files) {
    if (!label_.empty()) {
      label_ += '+';
    }
    label_ += f;
  }
  std::vector<GLuint> shaders;
  try {
    for (std::string_view file : files) {
      shaders.push_back(compileShader(stageOf(file), shaderSource(file), file));
    }
  } catch (...) {
    for (GLuint s : shaders) {
      glDeleteShader(s);
    }
    throw;
  }
  program_ = linkProgram(shaders, label_);
  for (std::string_view name : uniforms) {
    const std::string key(name);
    const GLint location = glGetUniformLocation(program_, key.c_str());
    if (location < 0) {
      glDeleteProgram(program_);
      program_ = 0;
      throw ShaderError(
          fmt::format("program {} has no active uniform '{}' (misspelt or unused?)", label_, key));
    }
    uniforms_.emplace(key, location);
  }
}

ShaderProgram::~ShaderProgram() {
  if (program_ != 0) {
    glDeleteProgram(program_);
  }
}

ShaderProgram::ShaderProgram(ShaderProgram&& other) noexcept
    : program_(std::exchange(other.program_, 0)), label_(std::move(other.label_)),
      uniforms_(std::move(other.uniforms_)) {}

ShaderProgram& ShaderProgram::operator=(ShaderProgram&& other) noexcept {
  if (this != &other) {
    if (program_ != 0) {
      glDeleteProgram(program_);
    }
    program_ = std::exchange(other.program_, 0);
    label_ = std::move(other.label_);
    uniforms_ = std::move(other.uniforms_);
  }
  return *this;
}

GLint ShaderProgram::uniform(std::string_view name) const {
  const auto it = uniforms_.find(name);
  if (it == uniforms_.end()) {
    throw ShaderError(
        fmt::format("program {}: uniform '{}' was not declared at construction", label_, name));
  }
  return it->second;
}

} // namespace depthcue::renderer
