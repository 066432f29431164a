#include "depthcue/renderer/framebuffer.hpp"

#include "depthcue/renderer/gl_context.hpp"

#include <cstring>
#include <fmt/format.h>

namespace depthcue::renderer {

namespace {

template <typename T>
void flipRows(Image<T>& image) {
  const std::size_t row = static_cast<std::size_t>(image.width) * image.channels;
  std::vector<T> scratch(row);
  for (int y = 0; y < image.height / 2; ++y) {
    T* top = image.pixels.data() + row * static_cast<std::size_t>(y);
    T* bottom = image.pixels.data() + row * static_cast<std::size_t>(image.height - 1 - y);
    std::memcpy(scratch.data(), top, row * sizeof(T));
    std::memcpy(top, bottom, row * sizeof(T));
    std::memcpy(bottom, scratch.data(), row * sizeof(T));
  }
}

} // namespace

Framebuffer::Framebuffer(int width, int height, ColourFormat format)
    : width_(width), height_(height), format_(format) {
  if (width <= 0 || height <= 0) {
    throw Error(fmt::format("framebuffer size {}x{} is not positive", width, height));
  }
  glCreateTextures(GL_TEXTURE_2D, 1, &colour_);
  glTextureStorage2D(colour_, 1, format == ColourFormat::Rgba8 ? GL_RGBA8 : GL_RGBA32F, width,
                     height);
  glTextureParameteri(colour_, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(colour_, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glCreateTextures(GL_TEXTURE_2D, 1, &depth_);
  glTextureStorage2D(depth_, 1, GL_DEPTH_COMPONENT32F, width, height);
  // Read with texelFetch (one texel per pixel), never filtered or compared.
  glTextureParameteri(depth_, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(depth_, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glCreateFramebuffers(1, &framebuffer_);
  glNamedFramebufferTexture(framebuffer_, GL_COLOR_ATTACHMENT0, colour_, 0);
  glNamedFramebufferTexture(framebuffer_, GL_DEPTH_ATTACHMENT, depth_, 0);
  const GLenum status = glCheckNamedFramebufferStatus(framebuffer_, GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw GlUnavailableError(
        fmt::format("framebuffer {}x{} incomplete (status 0x{:x})", width, height, status));
  }
}

Framebuffer::~Framebuffer() {
  glDeleteFramebuffers(1, &framebuffer_);
  glDeleteTextures(1, &depth_);
  glDeleteTextures(1, &colour_);
}

void Framebuffer::bind() const {
  bindViewport(0, 0, width_, height_);
}

void Framebuffer::bindViewport(int x, int y, int w, int h) const {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glViewport(x, y, w, h);
}

void Framebuffer::unbind() {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

Image8 Framebuffer::readRgba8() const {
  Image8 image(width_, height_, 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTextureImage(colour_, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                    static_cast<GLsizei>(image.pixels.size()), image.pixels.data());
  flipRows(image);
  return image;
}

ImageF Framebuffer::readRgbaFloat() const {
  ImageF image(width_, height_, 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glGetTextureImage(colour_, 0, GL_RGBA, GL_FLOAT,
                    static_cast<GLsizei>(image.pixels.size() * sizeof(float)), image.pixels.data());
  flipRows(image);
  return image;
}

} // namespace depthcue::renderer
