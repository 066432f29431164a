#include "depthcue/renderer/framebuffer.hpp"
#include "depthcue/renderer/gl_context.hpp"
#include "depthcue/renderer/shader_program.hpp"
#include "temp_files.hpp"

#include <catch2/catch.hpp>
#include <cstdlib>

using namespace depthcue::renderer;
using depthcue::test::TempDir;

TEST_CASE("a headless EGL context offers OpenGL 4.5 core and names its driver", "[gl]") {
  GlContext context;
  const GlInfo& info = context.info();
  CHECK_FALSE(info.vendor.empty());
  CHECK_FALSE(info.renderer.empty());
  GLint major = 0;
  GLint minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  CHECK(major * 10 + minor >= 45);
  GLint profile = 0;
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  CHECK((profile & GL_CONTEXT_CORE_PROFILE_BIT) != 0);
  CHECK_FALSE(info.platform.empty());
}

TEST_CASE("a shader program fills a framebuffer that reads back top-down", "[gl]") {
  GlContext context;
  Framebuffer target(8, 4);
  ShaderProgram fill({"fullscreen.vert", "solid_colour.frag"}, {"colour"});
  GLuint vao = 0;
  glCreateVertexArrays(1, &vao);
  glBindVertexArray(vao);
  target.bind();
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  fill.use();
  // Bottom half (GL rows 0-1) red; after readback those are image rows 2-3.
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, 8, 2);
  glUniform4f(fill.uniform("colour"), 1.0f, 0.0f, 0.0f, 1.0f);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDisable(GL_SCISSOR_TEST);
  GlContext::checkErrors("fill test");
  const Image8 image = target.readRgba8();
  CHECK(image.at(0, 0, 0) == 0);
  CHECK(image.at(7, 1, 0) == 0);
  CHECK(image.at(0, 2, 0) == 255);
  CHECK(image.at(7, 3, 0) == 255);
  CHECK(image.at(3, 3, 1) == 0);
  glDeleteVertexArrays(1, &vao);
}

TEST_CASE("a program missing a required uniform is reported by name", "[gl]") {
  GlContext context;
  CHECK_THROWS_WITH(
      ShaderProgram({"fullscreen.vert", "solid_colour.frag"}, {"colour", "exposureMs"}),
      "program fullscreen.vert+solid_colour.frag has no active uniform 'exposureMs' (misspelt or "
      "unused?)");
}

TEST_CASE("a shader that does not compile is reported with the file name", "[gl]") {
  GlContext context;
  const TempDir dir("shader");
  dir.write("broken.frag", "#version 450 core\nvoid main() { nonsense; }\n");
  setenv("DEPTHCUE_SHADER_DIR", dir.path().c_str(), 1);
  CHECK_THROWS_WITH(ShaderProgram({"broken.frag"}, {}),
                    Catch::StartsWith("shader broken.frag failed to compile: "));
  unsetenv("DEPTHCUE_SHADER_DIR");
}

TEST_CASE("an unknown shader file is reported by name") {
  CHECK_THROWS_WITH(shaderSource("nowhere.frag"),
                    "shader 'nowhere.frag' is not among the embedded shaders");
}

TEST_CASE("the embedded shaders include the full-screen triangle") {
  const auto names = embeddedShaderNames();
  CHECK(std::find(names.begin(), names.end(), "fullscreen.vert") != names.end());
  CHECK_THAT(shaderSource("fullscreen.vert"), Catch::StartsWith("#version 450 core"));
}

TEST_CASE("an EGL device index that does not exist names how many devices there are", "[gl]") {
  GlContextOptions options;
  options.platform = EglPlatform::Device;
  options.deviceIndex = 99;
  CHECK_THROWS_WITH(GlContext(options),
                    Catch::Matches("EGL: device index 99 requested, [0-9]+ device\\(s\\) found"));
}

TEST_CASE("the EGL platform and device come from the environment") {
  setenv("DEPTHCUE_EGL_PLATFORM", "surfaceless", 1);
  setenv("DEPTHCUE_EGL_DEVICE", "2", 1);
  const GlContextOptions options = glContextOptionsFromEnvironment();
  CHECK(options.platform == EglPlatform::Surfaceless);
  CHECK(options.deviceIndex == 2);
  setenv("DEPTHCUE_EGL_PLATFORM", "vulkan", 1);
  CHECK_THROWS_WITH(glContextOptionsFromEnvironment(),
                    "DEPTHCUE_EGL_PLATFORM: 'vulkan' is not auto, surfaceless or device");
  setenv("DEPTHCUE_EGL_PLATFORM", "auto", 1);
  setenv("DEPTHCUE_EGL_DEVICE", "first", 1);
  CHECK_THROWS_WITH(glContextOptionsFromEnvironment(),
                    "DEPTHCUE_EGL_DEVICE: 'first' is not a device index (0, 1, ...)");
  unsetenv("DEPTHCUE_EGL_PLATFORM");
  unsetenv("DEPTHCUE_EGL_DEVICE");
}
