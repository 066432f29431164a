#include "display_rendering.hpp"

#include "command_list.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/core/quoted_text.hpp"
#include "depthcue/protocols/display_description.hpp"
#include "depthcue/renderer/display_analytics.hpp"
#include "depthcue/renderer/display_renderer.hpp"
#include "depthcue/renderer/distortion_test.hpp"
#include "depthcue/renderer/frame_images.hpp"
#include "depthcue/renderer/gl_context.hpp"
#include "depthcue/renderer/light_field_simulator.hpp"
#include "depthcue/renderer/scene_rendering.hpp"
#include "depthcue/renderer/simulated_eyes.hpp"
#include "depthcue/stimuli/digest.hpp"
#include "depthcue/stimuli/scene_json.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <ostream>

namespace depthcue::app {

namespace fs = std::filesystem;

const char* const kDisplaySimulateUsage =
    "usage: depthcue display simulate FILE --scene SCENE.json --eye X,Y,Z --out FILE.png\n"
    "                                 [--eye-separation-mm S] [--width W] [--height H]\n\n"
    "Renders the scene's geometry into every projector view of light field display FILE and\n"
    "computes the image of the screen that an eye at (X,Y,Z) mm sees. With\n"
    "--eye-separation-mm, two eyes at X -/+ S/2 give FILE-left.png, FILE-right.png and a\n"
    "red-cyan anaglyph FILE.png.\n";

const char* const kDisplayDistortionTestUsage =
    "usage: depthcue display distortion-test FILE --viewer Y,Z --out DIR [--cube-mm A]\n"
    "                                        [--depth-mm D]\n\n"
    "The study's distortion test: the front faces of two wireframe cubes, one (white) projected\n"
    "for the display's design viewer, one (yellow) for a viewer at height Y and distance Z; the\n"
    "gap between them is the fixed-viewer distortion. Writes the light field views and\n"
    "framelets, and what the viewer at (0, Y, Z) sees through the simulator.\n"
    "  --cube-mm A   side of the cubes in mm (default 100)\n"
    "  --depth-mm D  depth of their front face in front of the screen in mm (default 50); every\n"
    "                projector must be able to project it (between its emitter and the design\n"
    "                viewer), and the viewer must be beyond it\n";

namespace {

const protocols::LightFieldDisplay& requireLightField(const protocols::DisplayDescription& d,
                                                      const Args& args) {
  if (d.lightField() == nullptr) {
    args.fail(fmt::format("{}: is a {} display; this needs a light field display", d.sourceName(),
                          protocols::displayKindName(d.kind())));
  }
  return *d.lightField();
}

fs::path requireOutDir(Args& args) {
  const auto out = args.option("out");
  if (!out) {
    args.fail("--out DIR is required");
  }
  std::error_code ec;
  fs::create_directories(*out, ec);
  if (ec) {
    throw IoError(fmt::format("{}: cannot create directory: {}", *out, ec.message()));
  }
  return *out;
}

int runRenderScene(Args& args, Streams& io) {
  const auto displayPath = args.option("display");
  const auto scenePath = args.option("scene");
  if (!displayPath) {
    args.fail("--display FILE is required");
  }
  if (!scenePath) {
    args.fail("--scene FILE.json is required");
  }
  renderer::RenderOptions options;
  if (auto yaw = args.number("orbit-yaw-deg")) {
    options.orbit.yawRad = *yaw * M_PI / 180.0;
  }
  if (auto pitch = args.number("orbit-pitch-deg")) {
    options.orbit.pitchRad = *pitch * M_PI / 180.0;
  }
  const fs::path out = requireOutDir(args);
  args.finish();

  const protocols::DisplayDescription display = protocols::loadDisplay(*displayPath);
  const stimuli::LoadedScene loaded = stimuli::readSceneJson(*scenePath);
  if (loaded.volumesWithoutVoxels > 0) {
    // Drawing the geometry alone would be a silently wrong picture of this scene.
    throw InputError(fmt::format(
        "{}: holds {} volume(s) without voxels; render-scene draws geometry; volumes are "
        "rendered by depthcue render from a protocol",
        *scenePath, loaded.volumesWithoutVoxels));
  }
  renderer::GlContext context;
  const renderer::SceneRendering rendering =
      renderer::renderSceneThrough(display, loaded.scene, options);
  renderer::writeFrameImages(display, rendering.frame, out);
  if (rendering.frame.lightField) {
    io.out << fmt::format("{} views, {} framelets, simulated design-viewer image\n{}\n",
                          rendering.frame.lightField->views.size(),
                          rendering.frame.lightField->framelets.size(),
                          outOfRangeLine(*rendering.outOfRange));
  }
  const std::string digest = stimuli::digestHex(stimuli::sceneDigest(loaded.scene));
  renderer::writeSceneManifest(display, rendering,
                               {*scenePath, digest, loaded.digestVerified, context.info()}, out);
  io.out << fmt::format("digest {}\nwrote {}\n", digest, out.string());
  return 0;
}

} // namespace

std::optional<glm::dvec3> optionalVec3(Args& args, std::string_view name, std::string_view shape) {
  const auto text = args.option(name);
  if (!text) {
    return std::nullopt;
  }
  const auto v = args.toNumberList(*text, 3, fmt::format("--{}", name), shape);
  return glm::dvec3{v[0], v[1], v[2]};
}

std::vector<double> positiveNumberList(Args& args, std::string_view name, const std::string& text,
                                       std::string_view what) {
  std::vector<double> values;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    const auto value = Args::parseDouble(item);
    if (!value || !(*value > 0.0) || !std::isfinite(*value)) {
      args.fail(fmt::format("--{}: {} is not {}", name, quotedText(item), what));
    }
    values.push_back(*value);
    start = comma + 1;
  }
  return values;
}

glm::dvec3 vec3Option(Args& args, std::string_view name, std::string_view shape) {
  const auto value = optionalVec3(args, name, shape);
  if (!value) {
    args.fail(fmt::format("--{} is required", name));
  }
  return *value;
}

std::string outOfRangeLine(const std::vector<renderer::ProjectorRange>& outOfRange) {
  if (outOfRange.empty()) {
    return "projectors out of range: none";
  }
  std::string ids;
  for (const auto& r : outOfRange) {
    ids += fmt::format("{}{}", ids.empty() ? "" : ", ", r.projector);
  }
  return fmt::format("projectors out of range: {} (ids {})", outOfRange.size(), ids);
}

int runDisplaySimulate(Args& args, Streams& io) {
  const std::string file = args.positional("display FILE");
  const auto scenePath = args.option("scene");
  if (!scenePath) {
    args.fail("--scene FILE.json is required");
  }
  const glm::dvec3 eye = vec3Option(args, "eye", "X,Y,Z (numbers in mm)");
  const auto outText = args.option("out");
  if (!outText) {
    args.fail("--out FILE.png is required");
  }
  const auto separation = args.number("eye-separation-mm");
  renderer::SimulatorOptions sim;
  if (auto w = args.integer("width")) {
    sim.widthPx = static_cast<int>(*w);
  }
  if (auto h = args.integer("height")) {
    sim.heightPx = static_cast<int>(*h);
  }
  args.finish();
  if (sim.widthPx < 16 || sim.widthPx > 8192 || sim.heightPx < 16 || sim.heightPx > 8192) {
    args.fail("--width and --height must be between 16 and 8192 pixels");
  }
  if (eye.z <= 0.0) {
    args.fail(fmt::format("--eye: z = {} mm is not in front of the screen (z > 0)", eye.z));
  }
  if (separation && *separation <= 0.0) {
    args.fail("--eye-separation-mm must be positive");
  }
  const protocols::DisplayDescription display = protocols::loadDisplay(file);
  const auto& lightField = requireLightField(display, args);
  const stimuli::LoadedScene loaded = stimuli::readSceneJson(*scenePath);
  renderer::GlContext context;
  const auto frame = renderer::renderLightField(lightField, loaded.scene);
  const fs::path out(*outText);
  if (!separation) {
    renderer::writePng(out, renderer::toImage8(renderer::simulateLightFieldView(
                                lightField, frame.views, eye, sim)));
    io.out << fmt::format("wrote {} (eye at {}, {}, {} mm)\n", out.string(), eye.x, eye.y, eye.z);
    return 0;
  }
  const auto files = renderer::writeEyePair(
      renderer::simulateEyePair(lightField, frame.views, eye, *separation, sim), out);
  io.out << fmt::format("wrote {}, {} and the anaglyph {}\n", files.left.string(),
                        files.right.string(), files.anaglyph.string());
  return 0;
}

int runDisplayDistortionTest(Args& args, Streams& io) {
  const std::string file = args.positional("display FILE");
  const auto viewerText = args.option("viewer");
  if (!viewerText) {
    args.fail("--viewer Y,Z is required");
  }
  const auto yz = args.toNumberList(*viewerText, 2, "--viewer", "Y,Z (numbers in mm)");
  const double cubeMm = args.number("cube-mm").value_or(100.0);
  const double depthMm = args.number("depth-mm").value_or(50.0);
  const fs::path out = requireOutDir(args);
  args.finish();
  if (cubeMm <= 0.0) {
    args.fail("--cube-mm must be positive");
  }
  if (yz[1] <= depthMm) {
    args.fail(fmt::format("--viewer: distance {} mm must be beyond the cube's front face at {} mm",
                          yz[1], depthMm));
  }
  const protocols::DisplayDescription display = protocols::loadDisplay(file);
  const auto& design = requireLightField(display, args);
  if (const auto unable = renderer::firstProjectorUnableToProject(design, depthMm)) {
    args.fail(fmt::format("--depth-mm {}: projector {} cannot project that depth (it must lie "
                          "between the emitter at z = {} mm and the design viewer at z = {} mm)",
                          depthMm, unable->projector, unable->emitterZMm, design.viewer.zMm));
  }
  const renderer::DistortionTestSetup setup{yz[0], yz[1], cubeMm, depthMm};
  renderer::GlContext context;
  const renderer::DistortionTest test = renderer::renderDistortionTest(design, setup);
  renderer::writeDistortionTest(design, setup, test, out);
  const renderer::ViewerDistortion& distortion = test.topEdge;
  io.out << fmt::format("viewer at y {} mm, z {} mm; design viewer at y {} mm, z {} mm\n", yz[0],
                        yz[1], design.viewer.yMm, design.viewer.zMm);
  io.out << fmt::format("top edge of the face: screen error {:.3f} mm, angle {:.4f} deg\n",
                        distortion.screenErrorMm, distortion.angleRad * 180.0 / M_PI);
  io.out << fmt::format("wrote {} (views/, framelets/, simulated_viewer.png)\n", out.string());
  return 0;
}

const Command& renderSceneCommand() {
  static const Command command{
      "render-scene", "render a scene JSON through a display: views, framelets, composed output",
      "usage: depthcue render-scene --display FILE --scene FILE.json --out DIR\n"
      "                             [--orbit-yaw-deg Y] [--orbit-pitch-deg P]\n\n"
      "Renders the geometry of a scene written by 'depthcue stimulus ...' through the display:\n"
      "a light field gives every projector view (views/), the framelets of the video signal\n"
      "(framelets/) and what the design viewer sees (simulated_design_viewer.png), and prints\n"
      "the projectors that would project part of the scene's bounding box outside their\n"
      "rectangle ('projectors out of range: N (ids ...)' or 'none'); a 2D monitor gives\n"
      "monitor.png; a stereo monitor left.png, right.png and composed.png. manifest.json,\n"
      "written last, records the scene digest, the GL driver and, for a light field,\n"
      "projectorsOutOfRange (the ids). Volumes are not drawn here: a scene that holds any is\n"
      "refused (depthcue render renders them from a protocol).\n",
      runRenderScene};
  return command;
}

} // namespace depthcue::app
