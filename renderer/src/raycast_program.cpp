#include "depthcue/renderer/raycast_program.hpp"

#include "depthcue/renderer/shader_program.hpp"

#include <fmt/format.h>
#include <vector>

namespace depthcue::renderer {

namespace {

std::string infoLog(GLuint object, bool program) {
  GLint length = 0;
  program ? glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length)
          : glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<std::size_t>(std::max(length, 1)));
  program ? glGetProgramInfoLog(object, length, nullptr, log.data())
          : glGetShaderInfoLog(object, length, nullptr, log.data());
  return std::string(log.data());
}

GLuint compile(GLenum stage, const std::string& source, const char* name) {
  const GLuint shader = glCreateShader(stage);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == 0) {
    const std::string log = infoLog(shader, false);
    glDeleteShader(shader);
    throw ShaderError(fmt::format("shader '{}' does not compile: {}", name, log));
  }
  return shader;
}

} // namespace

std::string raycastDefines(const RaycastOptions& o, bool overGeometry) {
  return fmt::format("#define RC_CLASS {}\n#define RC_LIGHTING {}\n#define RC_GRADIENT {}\n"
                     "#define RC_SKIPPING {}\n#define RC_OUTPUT {}\n#define RC_JITTER {}\n"
                     "#define RC_LOD {}\n#define RC_GEOMETRY {}\n",
                     static_cast<int>(o.classification), o.lighting.enabled ? 1 : 0,
                     static_cast<int>(o.gradient), o.emptySpaceSkipping ? 1 : 0,
                     static_cast<int>(o.output), o.jitter ? 1 : 0, o.mipLevel > 0 ? 1 : 0,
                     overGeometry ? 1 : 0);
}

GLuint compileRaycastProgram(const char* fragmentFile, const std::string& defines) {
  std::string fragment = shaderSource(fragmentFile);
  const auto versionEnd = fragment.find('\n');
  fragment.insert(versionEnd == std::string::npos ? fragment.size() : versionEnd + 1, defines);
  const GLuint vertex =
      compile(GL_VERTEX_SHADER, shaderSource("fullscreen.vert"), "fullscreen.vert");
  GLuint frag = 0;
  try {
    frag = compile(GL_FRAGMENT_SHADER, fragment, fragmentFile);
  } catch (...) {
    glDeleteShader(vertex);
    throw;
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, vertex);
  glAttachShader(program, frag);
  glLinkProgram(program);
  glDeleteShader(vertex);
  glDeleteShader(frag);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok == 0) {
    const std::string log = infoLog(program, true);
    glDeleteProgram(program);
    throw ShaderError(fmt::format("program '{}' does not link: {}", fragmentFile, log));
  }
  return program;
}

} // namespace depthcue::renderer
