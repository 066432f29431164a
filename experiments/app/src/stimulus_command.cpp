#include "command_list.hpp"

#include "depthcue/core/parse_number.hpp"

#include "depthcue/core/atomic_file.hpp"
#include "depthcue/core/error.hpp"
#include "depthcue/stimuli/branch_structure.hpp"
#include "depthcue/stimuli/cylinder_volume.hpp"
#include "depthcue/stimuli/digest.hpp"
#include "depthcue/stimuli/export.hpp"
#include "depthcue/stimuli/focus_squares.hpp"
#include "depthcue/stimuli/perlin_noise.hpp"
#include "depthcue/stimuli/rectangle_pair.hpp"
#include "depthcue/stimuli/scene_json.hpp"

#include <array>
#include <charconv>
#include <fmt/format.h>
#include <ostream>
#include <vector>

namespace depthcue::app {

namespace {

using namespace depthcue::stimuli;

std::uint64_t requiredSeed(Args& args, std::string_view sub) {
  const auto text = args.option("seed");
  if (!text) {
    args.fail(fmt::format("{}: --seed is required", sub));
  }
  const auto seed = parseUnsigned(*text);
  if (!seed) {
    args.fail(fmt::format("{}: --seed: '{}' is not a whole number in 0..2^64-1", sub, *text));
  }
  return *seed;
}

double requiredNumber(Args& args, std::string_view sub, std::string_view name) {
  const auto value = args.number(name);
  if (!value) {
    args.fail(fmt::format("{}: --{} is required", sub, name));
  }
  return *value;
}

int intOption(Args& args, std::string_view name, int fallback) {
  const auto value = args.integer(name);
  if (!value) {
    return fallback;
  }
  if (*value < -1000000000LL || *value > 1000000000LL) {
    args.fail(fmt::format("--{}: {} is out of range", name, *value));
  }
  return static_cast<int>(*value);
}

std::array<double, 3> triple(Args& args, std::string_view sub, std::string_view name,
                             std::array<double, 3> fallback) {
  const auto text = args.option(name);
  if (!text) {
    return fallback;
  }
  const std::vector<double> values = args.toNumberList(
      *text, 3, fmt::format("{}: --{}", sub, name), "three comma-separated numbers (e.g. 1,2,3)");
  return {values[0], values[1], values[2]};
}

std::string requiredOut(Args& args, std::string_view sub) {
  const auto out = args.option("out");
  if (!out || out->empty()) {
    args.fail(fmt::format("{}: --out FILE is required", sub));
  }
  return *out;
}

// Library validation errors, prefixed with the command that reached them.
template <typename Work>
auto withContext(std::string_view sub, Work&& work) {
  try {
    return work();
  } catch (const InputError& e) {
    throw InputError(fmt::format("depthcue stimulus {}: {}", sub, e.what()));
  } catch (const DomainError& e) {
    throw DomainError(fmt::format("depthcue stimulus {}: {}", sub, e.what()));
  }
}

int runPerlin(Args& args, Streams& io) {
  const double x = args.toReal(args.positional("X"), "X");
  const double y = args.toReal(args.positional("Y"), "Y");
  const double z = args.toReal(args.positional("Z"), "Z");
  args.finish();
  io.out << fmt::format("{:.17g}\n", perlinNoise(x, y, z));
  return 0;
}

int runCylinder(Args& args, Streams& io) {
  CylinderParams params;
  params.size = intOption(args, "size", params.size);
  params.seed = requiredSeed(args, "cylinder");
  const std::string out = requiredOut(args, "cylinder");
  params.radius = args.number("radius").value_or(params.radius);
  params.height = args.number("height").value_or(params.height);
  const auto axis = triple(args, "cylinder", "axis", {params.axis.x, params.axis.y, params.axis.z});
  params.axis = {axis[0], axis[1], axis[2]};
  params.frequency = args.number("frequency").value_or(params.frequency);
  params.fractal.octaves = intOption(args, "octaves", params.fractal.octaves);
  params.fractal.lacunarity = args.number("lacunarity").value_or(params.fractal.lacunarity);
  params.fractal.gain = args.number("gain").value_or(params.fractal.gain);
  params.contrast = args.number("contrast").value_or(params.contrast);
  params.edgeMm = args.number("edge-mm").value_or(params.edgeMm);
  const double speed = args.number("speed-deg-per-s").value_or(90.0);
  const bool asFloat = args.flag("float");
  const bool as16 = args.flag("uint16");
  if (asFloat && as16) {
    args.fail("cylinder: --float and --uint16 exclude each other");
  }
  params.voxelType = asFloat ? VoxelType::Float32 : as16 ? VoxelType::UInt16 : VoxelType::UInt8;
  args.finish();
  const bool raw = out.ends_with(".raw");
  if (!raw && !out.ends_with(".nrrd")) {
    args.fail(fmt::format("cylinder: --out '{}' must end in .nrrd or .raw", out));
  }
  const CylinderStimulus stimulus =
      withContext("cylinder", [&] { return makeCylinderStimulus(params, speed); });
  const VolumeData& volume = stimulus.scene.volumes.front().volume;
  withContext("cylinder", [&] {
    raw ? writeRawInf(out, volume) : writeNrrd(out, volume);
    return 0;
  });
  io.out << fmt::format("digest: {}\nrotation: {}\nwrote {}\n",
                        digestHex(sceneDigest(stimulus.scene)),
                        rotationDirectionName(stimulus.direction), out);
  return 0;
}

int runRectangles(Args& args, Streams& io) {
  RectanglePairParams params;
  params.baseSizeMm = requiredNumber(args, "rectangles", "base-mm");
  params.viewingDistanceMm = requiredNumber(args, "rectangles", "viewing-distance-mm");
  params.depthMm = requiredNumber(args, "rectangles", "depth-mm");
  params.seed = requiredSeed(args, "rectangles");
  params.aspect = args.number("aspect").value_or(params.aspect);
  params.frontZMm = args.number("front-z-mm").value_or(params.frontZMm);
  params.fieldOfViewDeg = args.number("field-of-view-deg").value_or(params.fieldOfViewDeg);
  params.marginMm = args.number("margin-mm").value_or(params.marginMm);
  params.compensateSize = !args.flag("no-compensation");
  const auto sceneOut = args.option("scene-out");
  args.finish();
  const RectanglePair pair = withContext("rectangles", [&] { return makeRectanglePair(params); });
  if (sceneOut) {
    // The full scene, for `depthcue render-scene`.
    depthcue::writeFileAtomically(*sceneOut, sceneJson(pair.scene));
  }
  io.out << rectanglePairJson(pair, params);
  return 0;
}

std::pair<int, int> parseLines(Args& args, const std::string& text) {
  const std::size_t dash = text.find('-');
  const auto bad = [&]() {
    args.fail(fmt::format("branches: --lines: '{}' is not LMIN-LMAX (e.g. 1-5)", text));
  };
  if (dash == std::string::npos || dash == 0) {
    bad();
  }
  const auto low = Args::parseInteger(std::string_view(text).substr(0, dash));
  const auto high = Args::parseInteger(std::string_view(text).substr(dash + 1));
  if (!low || !high || *low > 1000000 || *high > 1000000 || *low < 0 || *high < 0) {
    bad();
  }
  return {static_cast<int>(*low), static_cast<int>(*high)};
}

int runBranches(Args& args, Streams& io) {
  BranchParams params;
  params.branches = intOption(args, "branches", params.branches);
  if (const auto lines = args.option("lines")) {
    std::tie(params.minLines, params.maxLines) = parseLines(args, *lines);
  }
  params.minDistance = args.number("min-distance").value_or(params.minDistance);
  params.maxAttemptsPerVertex = intOption(args, "attempts", params.maxAttemptsPerVertex);
  params.seed = requiredSeed(args, "branches");
  const std::string out = requiredOut(args, "branches");
  const auto sceneOut = args.option("scene-out");
  args.finish();
  const BranchStructure structure =
      withContext("branches", [&] { return generateBranches(params); });
  const Scene scene = branchScene(structure, BranchPlacement{});
  const std::uint64_t digest = sceneDigest(scene);
  if (sceneOut) {
    depthcue::writeFileAtomically(*sceneOut, sceneJson(scene));
  }
  depthcue::writeFileAtomically(out, branchesJson(structure, params, digest));
  io.out << fmt::format("digest: {}\ntruth: {} corners\nunplaced vertices: {}\nwrote {}\n",
                        digestHex(digest), structure.truthCorners, structure.unplacedVertices, out);
  return 0;
}

int runFocusSquares(Args& args, Streams& io) {
  FocusSquaresParams params;
  params.depthsMm = triple(args, "focus-squares", "depths-mm", params.depthsMm);
  params.sizesMm = triple(args, "focus-squares", "sizes-mm", params.sizesMm);
  params.collectionXMm = triple(args, "focus-squares", "collections-x-mm", params.collectionXMm);
  params.collectionYMm = args.number("collection-y-mm").value_or(params.collectionYMm);
  params.lineWidthMm = args.number("line-width-mm").value_or(params.lineWidthMm);
  params.markerSizeMm = args.number("marker-mm").value_or(params.markerSizeMm);
  args.finish();
  const Scene scene = withContext("focus-squares", [&] { return makeFocusSquares(params); });
  io.out << sceneJson(scene);
  return 0;
}

int runStimulus(Args& args, Streams& io) {
  const std::string kind = args.positional("stimulus kind (perlin, cylinder, rectangles, "
                                           "branches, focus-squares)");
  if (kind == "perlin") {
    return runPerlin(args, io);
  }
  if (kind == "cylinder") {
    return runCylinder(args, io);
  }
  if (kind == "rectangles") {
    return runRectangles(args, io);
  }
  if (kind == "branches") {
    return runBranches(args, io);
  }
  if (kind == "focus-squares") {
    return runFocusSquares(args, io);
  }
  args.fail(fmt::format("unknown stimulus '{}' (known: perlin, cylinder, rectangles, branches, "
                        "focus-squares)",
                        kind));
}

} // namespace

const Command& stimulusCommand() {
  static const Command command{
      "stimulus", "generate a stimulus from its seed and print its digest",
      "usage: depthcue stimulus perlin X Y Z\n"
      "       depthcue stimulus cylinder --seed S --out FILE.nrrd|FILE.raw [--size N]\n"
      "           [--radius R] [--height H] [--axis X,Y,Z] [--frequency F] [--octaves K]\n"
      "           [--lacunarity L] [--gain G] [--contrast C] [--edge-mm E]\n"
      "           [--speed-deg-per-s V] [--float | --uint16]\n"
      "       depthcue stimulus rectangles --base-mm A --viewing-distance-mm N --depth-mm D\n"
      "           --seed S [--aspect H/W] [--front-z-mm Z] [--field-of-view-deg T]\n"
      "           [--margin-mm M] [--no-compensation] [--scene-out SCENE.json]\n"
      "       depthcue stimulus branches --seed S --out FILE.json [--branches B]\n"
      "           [--lines LMIN-LMAX] [--min-distance R] [--attempts K]\n"
      "           [--scene-out SCENE.json]\n"
      "       depthcue stimulus focus-squares [--depths-mm A,B,C] [--sizes-mm A,B,C]\n"
      "           [--collections-x-mm A,B,C] [--collection-y-mm Y] [--line-width-mm W]\n"
      "           [--marker-mm M]\n\n"
      "perlin prints Perlin's improved noise at (X, Y, Z) with 17 significant digits.\n"
      "cylinder writes the rotating-cylinder volume: NRRD, or RAW + .inf (8-bit only);\n"
      "  radius and height are fractions of the grid's edge (defaults 0.4, 0.8, size 128).\n"
      "rectangles prints the depth-discrimination pair as JSON.\n"
      "branches writes the branch structure as JSON (defaults: 20 branches, lines 1-5,\n"
      "  min distance 0.05 of the unit cube, 100 attempts per vertex).\n"
      "focus-squares prints the focus-squares scene as JSON; --marker-mm M adds four filled\n"
      "  M mm corner markers on the screen plane (default 0: none), which 'depthcue analyze\n"
      "  focus-stack' locates photos by.\n"
      "Every stimulus prints its scene digest; the same arguments give the same bytes.\n"
      "--scene-out writes the whole scene as JSON for 'depthcue render-scene' (focus-squares\n"
      "  prints it as its output).\n",
      runStimulus};
  return command;
}

} // namespace depthcue::app
