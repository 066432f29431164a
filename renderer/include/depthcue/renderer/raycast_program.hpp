#pragma once

// The ray caster's shader programs, specialised at compile time: the fragment shader of a
// compositing mode with `#define` lines for the options (see raycast_common.glsl), because
// llvmpipe runs both sides of every branch under a mask, so a uniform-selected option would
// cost every sample the price of all options.

#include "depthcue/renderer/gl.hpp"
#include "depthcue/renderer/raycast_options.hpp"

#include <string>

namespace depthcue::renderer {

// The defines of `options` ("#define RC_CLASS 1\n..."), also the program cache key;
// `overGeometry` selects the variant that reads a geometry layer (VolumeRaycaster's draws).
std::string raycastDefines(const RaycastOptions& options, bool overGeometry = false);

// Compiles fullscreen.vert and `fragmentFile` with `defines` inserted after its #version
// line; throws ShaderError with the compiler's log naming the file.
GLuint compileRaycastProgram(const char* fragmentFile, const std::string& defines);

} // namespace depthcue::renderer
