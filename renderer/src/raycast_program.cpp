#include "depthcue/renderer/raycast_program.hpp"

#include "depthcue/renderer/shader_program.hpp"

#include <fmt/format.h>
#include <vector>

namespace depthcue::renderer {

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
      compileShader(GL_VERTEX_SHADER, shaderSource("fullscreen.vert"), "fullscreen.vert");
  GLuint frag = 0;
  try {
    frag = compileShader(GL_FRAGMENT_SHADER, fragment, fragmentFile);
  } catch (...) {
    glDeleteShader(vertex);
    throw;
  }
  return linkProgram({vertex, frag}, fragmentFile);
}

} // namespace depthcue::renderer
