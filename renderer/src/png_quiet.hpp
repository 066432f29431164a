#pragma once

#include <png.h>

namespace depthcue::renderer {

// libpng handlers that report through our exceptions instead of printing to stderr: the
// error handler jumps back to the caller's setjmp, the warning handler stays silent.
void quietPngError(png_structp png, png_const_charp message);
void quietPngWarning(png_structp png, png_const_charp message);

} // namespace depthcue::renderer
