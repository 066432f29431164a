#pragma once

// A headless OpenGL 4.5 core context through EGL: surfaceless on Mesa (llvmpipe here),
// the EGL device platform on NVIDIA hosts. One context per object, made current on the
// creating thread; rendering goes to framebuffer objects (see framebuffer.hpp).

#include "depthcue/core/error.hpp"

#include <memory>
#include <string>

namespace depthcue::renderer {

// No usable GL: no EGL display, no OpenGL 4.5 core, no context. The message names what was
// found (EGL version and vendor, the best GL version) so the user can act on it.
class GlUnavailableError : public Error {
public:
  using Error::Error;
};

enum class EglPlatform {
  Automatic,   // device platform if a GPU device is enumerated, else surfaceless, else default
  Surfaceless, // EGL_MESA_platform_surfaceless
  Device,      // EGL_EXT_platform_device (deviceIndex picks the device)
};

struct GlContextOptions {
  EglPlatform platform = EglPlatform::Automatic;
  int deviceIndex = 0;
  bool debugOutput = false; // KHR_debug messages to stderr (development aid)
};

// Options from the environment, so every command can pick the GPU without a flag of its own:
// DEPTHCUE_EGL_PLATFORM = auto | surfaceless | device, DEPTHCUE_EGL_DEVICE = device index.
// Throws UsageError naming the variable for a value it does not understand.
GlContextOptions glContextOptionsFromEnvironment();

// What the driver says about itself, recorded in every session's provenance.
struct GlInfo {
  std::string vendor;
  std::string renderer;
  std::string version;
  std::string glslVersion;
  std::string eglVendor;
  std::string eglVersion;
  std::string platform; // "surfaceless", "device 0", "default"
};

class GlContext {
public:
  explicit GlContext(const GlContextOptions& options = glContextOptionsFromEnvironment());
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  const GlInfo& info() const { return info_; }
  void makeCurrent();

  // Throws GlUnavailableError naming the first GL error flag set, with `where` for context;
  // for checks after set-up work, never per frame.
  static void checkErrors(const char* where);

private:
  struct Egl;
  std::unique_ptr<Egl> egl_;
  GlInfo info_;
};

} // namespace depthcue::renderer
