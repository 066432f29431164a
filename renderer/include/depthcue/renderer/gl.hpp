#pragma once

// The OpenGL 4.5 core API. libOpenGL (GLVND) exports every core entry point, so no loader
// is needed; this header is the only place that includes the GL headers.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
