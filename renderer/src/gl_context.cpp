#include "depthcue/renderer/gl_context.hpp"

#include "depthcue/core/parse_number.hpp"
#include "depthcue/renderer/gl.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fmt/format.h>
#include <limits>
#include <string_view>
#include <vector>

namespace depthcue::renderer {

namespace {

bool hasExtension(const char* list, std::string_view name) {
  if (list == nullptr) {
    return false;
  }
  std::string_view all(list);
  std::size_t pos = 0;
  while ((pos = all.find(name, pos)) != std::string_view::npos) {
    const bool startOk = pos == 0 || all[pos - 1] == ' ';
    const bool endOk = pos + name.size() == all.size() || all[pos + name.size()] == ' ';
    if (startOk && endOk) {
      return true;
    }
    pos += name.size();
  }
  return false;
}

std::string glString(GLenum name) {
  const auto* text = glGetString(name);
  return text != nullptr ? reinterpret_cast<const char*>(text) : std::string{};
}

void APIENTRY debugCallback(GLenum, GLenum type, GLuint, GLenum severity, GLsizei,
                            const GLchar* message, const void*) {
  if (severity == GL_DEBUG_SEVERITY_NOTIFICATION) {
    return;
  }
  std::fprintf(stderr, "GL debug (type 0x%x): %s\n", type, message);
}

} // namespace

GlContextOptions glContextOptionsFromEnvironment() {
  GlContextOptions options;
  if (const char* platform = std::getenv("DEPTHCUE_EGL_PLATFORM"); platform && *platform) {
    const std::string_view value(platform);
    if (value == "auto") {
      options.platform = EglPlatform::Automatic;
    } else if (value == "surfaceless") {
      options.platform = EglPlatform::Surfaceless;
    } else if (value == "device") {
      options.platform = EglPlatform::Device;
    } else {
      throw UsageError(
          fmt::format("DEPTHCUE_EGL_PLATFORM: '{}' is not auto, surfaceless or device", value));
    }
  }
  if (const char* device = std::getenv("DEPTHCUE_EGL_DEVICE"); device && *device) {
    const std::string_view value(device);
    const auto index = parseInteger(value);
    if (!index || *index < 0 || *index > std::numeric_limits<int>::max()) {
      throw UsageError(
          fmt::format("DEPTHCUE_EGL_DEVICE: '{}' is not a device index (0, 1, ...)", value));
    }
    options.deviceIndex = static_cast<int>(*index);
  }
  return options;
}

struct GlContext::Egl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
};

GlContext::GlContext(const GlContextOptions& options) : egl_(std::make_unique<Egl>()) {
  const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));

  auto tryDevice = [&]() -> EGLDisplay {
    if (!hasExtension(clientExtensions, "EGL_EXT_platform_device") || !getPlatformDisplay) {
      return EGL_NO_DISPLAY;
    }
    auto queryDevices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    if (!queryDevices) {
      return EGL_NO_DISPLAY;
    }
    EGLint count = 0;
    if (!queryDevices(0, nullptr, &count) || count <= 0) {
      return EGL_NO_DISPLAY;
    }
    std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
    queryDevices(count, devices.data(), &count);
    if (options.deviceIndex < 0 || options.deviceIndex >= count) {
      throw GlUnavailableError(fmt::format("EGL: device index {} requested, {} device(s) found",
                                           options.deviceIndex, count));
    }
    // Mesa lists its software device too; in automatic mode only a hardware device counts.
    auto queryDeviceString = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
        eglGetProcAddress("eglQueryDeviceStringEXT"));
    EGLDeviceEXT device = devices[static_cast<std::size_t>(options.deviceIndex)];
    if (options.platform == EglPlatform::Automatic && queryDeviceString) {
      const char* deviceExtensions = queryDeviceString(device, EGL_EXTENSIONS);
      if (hasExtension(deviceExtensions, "EGL_MESA_device_software")) {
        return EGL_NO_DISPLAY;
      }
    }
    info_.platform = fmt::format("device {}", options.deviceIndex);
    return getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
  };
  auto trySurfaceless = [&]() -> EGLDisplay {
    if (!hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless") || !getPlatformDisplay) {
      return EGL_NO_DISPLAY;
    }
    info_.platform = "surfaceless";
    return getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  };

  EGLDisplay display = EGL_NO_DISPLAY;
  switch (options.platform) {
  case EglPlatform::Device:
    display = tryDevice();
    break;
  case EglPlatform::Surfaceless:
    display = trySurfaceless();
    break;
  case EglPlatform::Automatic:
    display = tryDevice();
    if (display == EGL_NO_DISPLAY) {
      display = trySurfaceless();
    }
    if (display == EGL_NO_DISPLAY) {
      info_.platform = "default";
      display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    }
    break;
  }
  if (display == EGL_NO_DISPLAY) {
    throw GlUnavailableError(
        fmt::format("EGL: no display for the requested platform (client extensions: {})",
                    clientExtensions != nullptr ? clientExtensions : "none"));
  }
  EGLint major = 0;
  EGLint minor = 0;
  if (!eglInitialize(display, &major, &minor)) {
    throw GlUnavailableError(
        fmt::format("EGL: eglInitialize failed on the {} platform (error 0x{:x})", info_.platform,
                    static_cast<unsigned>(eglGetError())));
  }
  egl_->display = display;
  info_.eglVendor = eglQueryString(display, EGL_VENDOR);
  info_.eglVersion = eglQueryString(display, EGL_VERSION);

  if (!eglBindAPI(EGL_OPENGL_API)) {
    throw GlUnavailableError(fmt::format("EGL {} ({}): desktop OpenGL is not supported",
                                         info_.eglVersion, info_.eglVendor));
  }
  const char* displayExtensions = eglQueryString(display, EGL_EXTENSIONS);
  EGLConfig config = nullptr;
  if (!hasExtension(displayExtensions, "EGL_KHR_no_config_context")) {
    const EGLint configAttributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLint configs = 0;
    if (!eglChooseConfig(display, configAttributes, &config, 1, &configs) || configs == 0) {
      throw GlUnavailableError(
          fmt::format("EGL {} ({}): no OpenGL-capable config", info_.eglVersion, info_.eglVendor));
    }
  }
  std::vector<EGLint> contextAttributes = {
      EGL_CONTEXT_MAJOR_VERSION,       4,
      EGL_CONTEXT_MINOR_VERSION,       5,
      EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT};
  if (options.debugOutput) {
    contextAttributes.push_back(EGL_CONTEXT_OPENGL_DEBUG);
    contextAttributes.push_back(EGL_TRUE);
  }
  contextAttributes.push_back(EGL_NONE);
  egl_->context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttributes.data());
  if (egl_->context == EGL_NO_CONTEXT) {
    // Say what the driver does offer, so "too old" is not a mystery.
    const EGLint anyAttributes[] = {EGL_NONE};
    EGLContext probe = eglCreateContext(display, config, EGL_NO_CONTEXT, anyAttributes);
    std::string found = "no OpenGL context at all";
    if (probe != EGL_NO_CONTEXT && eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, probe)) {
      found = fmt::format("OpenGL {} ({})", glString(GL_VERSION), glString(GL_RENDERER));
      eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    if (probe != EGL_NO_CONTEXT) {
      eglDestroyContext(display, probe);
    }
    eglTerminate(display);
    egl_->display = EGL_NO_DISPLAY;
    throw GlUnavailableError(
        fmt::format("OpenGL 4.5 core profile is required, but EGL {} ({}) offers {}",
                    info_.eglVersion, info_.eglVendor, found));
  }
  makeCurrent();
  info_.vendor = glString(GL_VENDOR);
  info_.renderer = glString(GL_RENDERER);
  info_.version = glString(GL_VERSION);
  info_.glslVersion = glString(GL_SHADING_LANGUAGE_VERSION);
  if (options.debugOutput) {
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(debugCallback, nullptr);
  }
}

GlContext::~GlContext() {
  if (egl_ && egl_->display != EGL_NO_DISPLAY) {
    eglMakeCurrent(egl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (egl_->context != EGL_NO_CONTEXT) {
      eglDestroyContext(egl_->display, egl_->context);
    }
    eglTerminate(egl_->display);
  }
}

void GlContext::makeCurrent() {
  if (!eglMakeCurrent(egl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, egl_->context)) {
    throw GlUnavailableError(fmt::format("EGL: eglMakeCurrent failed (error 0x{:x})",
                                         static_cast<unsigned>(eglGetError())));
  }
}

void GlContext::checkErrors(const char* where) {
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) {
    throw GlUnavailableError(fmt::format("OpenGL error 0x{:x} in {}", error, where));
  }
}

} // namespace depthcue::renderer
