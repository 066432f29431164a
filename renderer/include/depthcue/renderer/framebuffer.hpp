#pragma once

// An offscreen render target: one colour texture (8-bit or float RGBA) and a depth texture
// (32-bit float; a texture rather than a renderbuffer so the ray caster can read where the
// scene's geometry lies), with readback to CPU images.

#include "depthcue/renderer/gl.hpp"
#include "depthcue/renderer/image.hpp"

namespace depthcue::renderer {

enum class ColourFormat {
  Rgba8,   // display output
  Rgba32F, // accumulation and measurements (X-ray sums above 1, exact comparisons)
};

class Framebuffer {
public:
  Framebuffer(int width, int height, ColourFormat format = ColourFormat::Rgba8);
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  ColourFormat format() const { return format_; }
  GLuint colourTexture() const { return colour_; }
  GLuint depthTexture() const { return depth_; }
  GLuint id() const { return framebuffer_; }

  // Binds for drawing and sets the viewport to the whole target.
  void bind() const;
  // Binds and sets the viewport to a sub-rectangle (x, y from the bottom-left, GL style).
  void bindViewport(int x, int y, int w, int h) const;
  static void unbind();

  // Readback with row 0 at the top (images are stored top-down, GL is bottom-up).
  Image8 readRgba8() const;
  ImageF readRgbaFloat() const;

private:
  int width_;
  int height_;
  ColourFormat format_;
  GLuint framebuffer_ = 0;
  GLuint colour_ = 0;
  GLuint depth_ = 0;
};

} // namespace depthcue::renderer
