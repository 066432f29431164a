#include "depthcue/renderer/volume_raycaster.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/core/random.hpp"
#include "depthcue/renderer/framebuffer.hpp"
#include "depthcue/renderer/gl_context.hpp"
#include "depthcue/renderer/macro_cells.hpp"
#include "depthcue/renderer/preintegration.hpp"
#include "depthcue/renderer/raycast_program.hpp"
#include "depthcue/renderer/shader_program.hpp"
#include "depthcue/renderer/volume_texture.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <map>
#include <optional>
#include <tuple>

namespace depthcue::renderer {

namespace {

// Mirror of the RaycastParams block in raycast_common.glsl (std140: only vec4, mat4 and ivec4
// members, so the C++ layout is the GLSL one).
struct RaycastUniforms {
  glm::mat4 worldToTex{1.0f};
  glm::mat4 invViewProjection{1.0f};
  glm::mat4 localToWorld{1.0f};
  glm::vec4 extentMm{0.0f};
  glm::vec4 viewport{0.0f};
  glm::vec4 lfEmitter{0.0f};
  glm::vec4 lfViewer{0.0f};
  glm::vec4 lfRect{0.0f};
  glm::vec4 background{0.0f};
  glm::vec4 lighting{0.0f};
  glm::vec4 params0{0.0f};
  glm::vec4 params1{0.0f};
  glm::vec4 texelStep{0.0f};
  glm::vec4 tableMap{0.0f};
  glm::vec4 valueMap{0.0f};
  glm::vec4 cellScale{0.0f};
  glm::ivec4 cellDims{0};
  glm::ivec4 flags{0};
  glm::ivec4 flags2{0};
  glm::ivec4 noiseOffset{0};
  glm::vec4 activeLo{0.0f}; // box of the cells that can contribute, texture coordinates
  glm::vec4 activeHi{0.0f};
  glm::vec4 mipRange{0.0f}; // MIP: x floor (values at or below it look like no sample), y ceiling
};
static_assert(sizeof(RaycastUniforms) == 3 * 64 + 20 * 16);

constexpr int kNoiseSize = 64;
// Texture units of the geometry layer's colour and depth (raycast_common.glsl).
constexpr GLuint kGeometryColourUnit = 7;
constexpr GLuint kGeometryDepthUnit = 8;
// Pre-integration tables are n × n: larger 1D tables are resampled to this many entries.
constexpr std::size_t kMaxPreintegrationEntries = 512;

const char* fragmentShaderOf(CompositingMode mode) {
  switch (mode) {
  case CompositingMode::XRay:
    return "raycast_xray.frag";
  case CompositingMode::Mip:
    return "raycast_mip.frag";
  case CompositingMode::Iso:
    return "raycast_iso.frag";
  case CompositingMode::Dvr:
    return "raycast_dvr.frag";
  case CompositingMode::DvrIsoEveryStep:
    return "raycast_dvr_iso.frag";
  case CompositingMode::DvrIsoIfClause:
    return "raycast_dvr_iso_if.frag";
  }
  return "raycast_dvr.frag";
}

bool usesGradients(const RaycastOptions& o) {
  const bool shaded = o.mode == CompositingMode::Iso || o.mode == CompositingMode::Dvr ||
                      o.mode == CompositingMode::DvrIsoEveryStep ||
                      o.mode == CompositingMode::DvrIsoIfClause;
  const bool needsNormal = o.lighting.enabled || (o.mode == CompositingMode::Iso &&
                                                  o.output == RaycastOutput::FirstHitNormal);
  return shaded && needsNormal;
}

CellCriterion criterionOf(const RaycastOptions& o) {
  if (o.mode == CompositingMode::Mip) {
    return CellCriterion::AboveThreshold; // a cell matters if it can exceed the MIP floor
  }
  if (o.mode == CompositingMode::Iso) {
    return CellCriterion::AboveIso;
  }
  if (o.classification == Classification::WhiteTimesValue) {
    return CellCriterion::AnyValue;
  }
  return CellCriterion::AnyOpacity;
}

// A trilinear sample at mip level L reads texels 2^L voxels wide, so it can see level-0
// voxels up to 2^L (2^L + 1 for odd sizes) beyond its macro cell, more than the grid's
// one-voxel border. Widening every cell's range by its neighbours within `radius` cells gives
// a border of 8 radius + 1 voxels, enough for radius = ceil(2^L / 8).
MacroCellGrid dilatedCells(const MacroCellGrid& grid, int radius) {
  MacroCellGrid out = grid;
  const glm::ivec3 d = grid.dims;
  auto index = [&](glm::ivec3 c) {
    return static_cast<std::size_t>(c.x) +
           static_cast<std::size_t>(d.x) *
               (static_cast<std::size_t>(c.y) + static_cast<std::size_t>(d.y) * c.z);
  };
  // Separable: the box's min / max is the per-axis window's, applied axis by axis.
  for (int axis = 0; axis < 3; ++axis) {
    const std::vector<float> lo = out.minValue;
    const std::vector<float> hi = out.maxValue;
    for (glm::ivec3 c(0); c.z < d.z; ++c.z) {
      for (c.y = 0; c.y < d.y; ++c.y) {
        for (c.x = 0; c.x < d.x; ++c.x) {
          float a = lo[index(c)];
          float b = hi[index(c)];
          glm::ivec3 n = c;
          for (n[axis] = std::max(0, c[axis] - radius);
               n[axis] <= std::min(d[axis] - 1, c[axis] + radius); ++n[axis]) {
            a = std::min(a, lo[index(n)]);
            b = std::max(b, hi[index(n)]);
          }
          out.minValue[index(c)] = a;
          out.maxValue[index(c)] = b;
        }
      }
    }
  }
  return out;
}

struct RaySource {
  bool lightField = false;
  glm::dmat4 invViewProjection{1.0};
  LightFieldProjectionParams projector;
};

GLuint createTexture(GLenum target) {
  GLuint t = 0;
  glCreateTextures(target, 1, &t);
  glTextureParameteri(t, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(t, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(t, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(t, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTextureParameteri(t, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  return t;
}

} // namespace

glm::dmat4 volumeBoxToWorld(const stimuli::VolumeInstance& instance, double timeS) {
  const double angleRad = glm::radians(instance.spinDegPerS * timeS);
  glm::dmat4 m = glm::translate(glm::dmat4(1.0), instance.centreMm);
  if (angleRad != 0.0) {
    m = glm::rotate(m, angleRad, glm::normalize(instance.spinAxis));
  }
  m = glm::scale(m, instance.volume.extentMm());
  return glm::translate(m, glm::dvec3(-0.5));
}

struct VolumeRaycaster::State {
  std::optional<stimuli::VolumeInstance> instance; // placement; voxels released after upload
  glm::uvec3 dims{0};
  glm::dvec3 spacingMm{1.0};
  VolumeTexture volume;
  MacroCellGrid cells;
  TransferFunction function;
  bool haveFunction = false;
  TransferFunctionTable table;
  RaycastOptions options;
  std::map<std::pair<CompositingMode, std::string>, GLuint> programs; // by mode and defines
  GLuint vao = 0;
  GLuint ubo = 0;
  GLuint tableTex = 0;
  GLuint correctedTableTex = 0;
  std::optional<double> correctedFor;
  GLuint preintTex = 0;
  GLuint cellTex = 0;
  GLuint noiseTex = 0;
  // What the lazily built resources were built for.
  std::optional<double> preintLength;
  std::optional<std::tuple<CellCriterion, double, int>> cellsFor; // and the dilation radius
  glm::vec3 activeLo{0.0f}; // box of the active cells (texture coordinates); empty: lo > hi
  glm::vec3 activeHi{0.0f};
  glm::vec2 mipRange{-1.0f, 2.0f};
  std::optional<std::uint64_t> noiseSeed;
  std::unique_ptr<Framebuffer> scratch; // reduced-resolution views
  // Kept until the gradients are built (only modes with shading need them).
  std::optional<stimuli::VolumeData> gradientSource;
  // The voxel type of the volume set, which fixes the 1D table's size (kept apart from
  // gradientSource, which is released once the gradients are on the GPU).
  std::optional<stimuli::VoxelType> voxelType;
  // What prepare() builds is current for the options, function and volume set: draws skip it.
  bool prepared = false;
  GLuint program = 0; // the compiled program for the current mode and defines
  // Its variant over a geometry layer: compiled at the first such draw, so volume-only
  // sessions never pay for it.
  GLuint geometryProgram = 0;

  State() {
    glCreateVertexArrays(1, &vao);
    glCreateBuffers(1, &ubo);
    glNamedBufferData(ubo, sizeof(RaycastUniforms), nullptr, GL_DYNAMIC_DRAW);
    tableTex = createTexture(GL_TEXTURE_1D);
    preintTex = createTexture(GL_TEXTURE_2D);
    noiseTex = createTexture(GL_TEXTURE_2D);
    glTextureParameteri(noiseTex, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(noiseTex, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  }
  ~State() {
    for (const auto& [key, id] : programs) {
      glDeleteProgram(id);
    }
    glDeleteVertexArrays(1, &vao);
    glDeleteBuffers(1, &ubo);
    glDeleteTextures(1, &tableTex);
    glDeleteTextures(1, &correctedTableTex);
    glDeleteTextures(1, &preintTex);
    glDeleteTextures(1, &cellTex);
    glDeleteTextures(1, &noiseTex);
  }
  State(const State&) = delete;
  State& operator=(const State&) = delete;

  double referenceMm() const { return std::min({spacingMm.x, spacingMm.y, spacingMm.z}); }
  // The program of the current options (over a geometry layer or not), compiled once.
  GLuint cachedProgram(bool overGeometry);
  void drawView(double stepMm, const RaySource& source, const ViewportPx& target,
                const VolumeFrame& frame, int viewIndex, const Framebuffer* geometry);
};

GLuint VolumeRaycaster::State::cachedProgram(bool overGeometry) {
  const auto key = std::pair(options.mode, raycastDefines(options, overGeometry));
  auto found = programs.find(key);
  if (found == programs.end()) {
    found = programs.emplace(key, compileRaycastProgram(fragmentShaderOf(options.mode), key.second))
                .first;
  }
  return found->second;
}

VolumeRaycaster::VolumeRaycaster() : state_(std::make_unique<State>()) {}
VolumeRaycaster::~VolumeRaycaster() = default;

void VolumeRaycaster::setVolume(const stimuli::VolumeInstance& instance) {
  State& s = *state_;
  s.volume.uploadValues(instance.volume);
  s.cells = buildMacroCells(instance.volume);
  s.dims = instance.volume.dims;
  s.spacingMm = instance.volume.spacingMm;
  s.gradientSource = instance.volume;
  s.voxelType = instance.volume.type();
  s.prepared = false;
  stimuli::VolumeInstance placement = instance;
  placement.volume.voxels = std::vector<std::uint8_t>{};
  s.instance = std::move(placement);
  s.cellsFor.reset();
  glDeleteTextures(1, &s.cellTex);
  s.cellTex = createTexture(GL_TEXTURE_3D);
  glTextureParameteri(s.cellTex, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(s.cellTex, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTextureStorage3D(s.cellTex, 1, GL_RGBA32F, s.cells.dims.x, s.cells.dims.y, s.cells.dims.z);
  if (s.haveFunction) {
    setTransferFunction(s.function); // the table size depends on the voxel type
  }
  GlContext::checkErrors("volume upload");
}

void VolumeRaycaster::setTransferFunction(const TransferFunction& function) {
  State& s = *state_;
  validateTransferFunction(function);
  s.function = function;
  s.haveFunction = true;
  const int bits = !s.voxelType || *s.voxelType == stimuli::VoxelType::UInt8 ? 8 : 16;
  s.table = sampleTransferFunction(function, transferFunctionEntries(bits));
  glDeleteTextures(1, &s.tableTex);
  s.tableTex = createTexture(GL_TEXTURE_1D);
  glTextureStorage1D(s.tableTex, 1, GL_RGBA32F, static_cast<GLsizei>(s.table.size()));
  glTextureSubImage1D(s.tableTex, 0, 0, static_cast<GLsizei>(s.table.size()), GL_RGBA, GL_FLOAT,
                      s.table.rgba.data());
  s.preintLength.reset();
  s.correctedFor.reset();
  s.cellsFor.reset();
  s.prepared = false;
}

void VolumeRaycaster::setOptions(const RaycastOptions& options) {
  validateRaycastOptions(options);
  state_->options = options;
  state_->prepared = false;
}

std::size_t VolumeRaycaster::transferTableEntries() const {
  return state_->table.size();
}

const RaycastOptions& VolumeRaycaster::options() const {
  return state_->options;
}

double VolumeRaycaster::stepMm() const {
  return state_->options.stepVoxels * state_->referenceMm();
}

void VolumeRaycaster::prepare() {
  State& s = *state_;
  const RaycastOptions& o = s.options;
  if (s.prepared) {
    return; // nothing changed since the last call: per-view draws pay nothing here
  }
  if (!s.instance) {
    throw Error("ray casting: no volume set");
  }
  if (!s.haveFunction) {
    TransferFunction identity; // white, opacity = value: usable before a function is chosen
    identity.points = {{0.0, {1.0, 1.0, 1.0, 0.0}}, {1.0, {1.0, 1.0, 1.0, 1.0}}};
    setTransferFunction(identity);
  }
  s.program = s.cachedProgram(false);
  s.geometryProgram = 0;
  if (usesGradients(o) && o.gradient == GradientSource::Precomputed && !s.volume.hasGradients()) {
    s.volume.uploadGradients(*s.gradientSource);
  }
  if (s.volume.hasGradients()) {
    s.gradientSource.reset(); // gradients exist: the CPU copy is no longer needed
  }
  s.volume.ensureLevels(o.mipLevel);
  s.volume.selectLevel(o.mipLevel);
  const double lengthRatio = o.stepVoxels;
  if (o.classification == Classification::PreIntegrated && s.preintLength != lengthRatio) {
    const TransferFunctionTable resampled =
        s.table.size() > kMaxPreintegrationEntries
            ? sampleTransferFunction(s.function, kMaxPreintegrationEntries)
            : s.table;
    const PreintegrationTable pre = buildPreintegrationTable(resampled, lengthRatio);
    glDeleteTextures(1, &s.preintTex);
    s.preintTex = createTexture(GL_TEXTURE_2D);
    const auto n = static_cast<GLsizei>(pre.size);
    glTextureStorage2D(s.preintTex, 1, GL_RGBA32F, n, n);
    glTextureSubImage2D(s.preintTex, 0, 0, 0, n, n, GL_RGBA, GL_FLOAT, pre.rgba.data());
    s.preintLength = lengthRatio;
  }
  if (s.correctedFor != lengthRatio) {
    // Post-classification: the table premultiplied and opacity-corrected for the step once
    // here, instead of a pow() per sample.
    std::vector<glm::vec4> corrected(s.table.size());
    for (std::size_t i = 0; i < corrected.size(); ++i) {
      const glm::vec4 c = s.table.rgba[i];
      const auto a = static_cast<float>(opacityCorrected(c.a, lengthRatio));
      corrected[i] = glm::vec4(glm::vec3(c) * a, a);
    }
    glDeleteTextures(1, &s.correctedTableTex);
    s.correctedTableTex = createTexture(GL_TEXTURE_1D);
    glTextureStorage1D(s.correctedTableTex, 1, GL_RGBA32F, static_cast<GLsizei>(corrected.size()));
    glTextureSubImage1D(s.correctedTableTex, 0, 0, static_cast<GLsizei>(corrected.size()), GL_RGBA,
                        GL_FLOAT, corrected.data());
    s.correctedFor = lengthRatio;
  }
  const MipValueRange mip = mipValueRange(
      o.classification == Classification::WhiteTimesValue ? nullptr : &s.table, s.cells);
  s.mipRange = glm::vec2(static_cast<float>(mip.floor), static_cast<float>(mip.ceiling));
  const CellCriterion criterion = criterionOf(o);
  const int radius =
      o.mipLevel > 0 ? ((1 << o.mipLevel) + s.cells.cellVoxels - 1) / s.cells.cellVoxels : 0;
  const std::tuple<CellCriterion, double, int> cellKey{
      criterion, criterion == CellCriterion::AboveThreshold ? s.mipRange.x : o.isoValue, radius};
  if (s.cellsFor != cellKey) {
    const MacroCellGrid dilated = radius > 0 ? dilatedCells(s.cells, radius) : MacroCellGrid{};
    const MacroCellGrid& cells = radius > 0 ? dilated : s.cells;
    const auto active =
        activeMacroCells(cells, std::get<0>(cellKey), s.table, std::get<1>(cellKey));
    const CellBox box = activeCellBox(cells, active);
    // A hundredth of a cell of margin: samples on the box's faces follow the per-cell test.
    const glm::dvec3 cellTex = static_cast<double>(s.cells.cellVoxels) / glm::dvec3(s.dims);
    s.activeLo = glm::vec3((glm::dvec3(box.lo) - 0.01) * cellTex);
    s.activeHi = glm::vec3((glm::dvec3(box.hi) + 0.01) * cellTex);
    if (box.lo == box.hi) { // nothing can contribute: an inverted box that every ray misses
      s.activeLo = glm::vec3(2.0f);
      s.activeHi = glm::vec3(-1.0f);
    }
    std::vector<glm::vec4> texels(s.cells.cellCount());
    for (std::size_t c = 0; c < texels.size(); ++c) {
      texels[c] = {cells.minValue[c], cells.maxValue[c], active[c], 0.0f};
    }
    glTextureSubImage3D(s.cellTex, 0, 0, 0, 0, s.cells.dims.x, s.cells.dims.y, s.cells.dims.z,
                        GL_RGBA, GL_FLOAT, texels.data());
    s.cellsFor = cellKey;
  }
  if (o.jitter && s.noiseSeed != o.jitterSeed) {
    Random random(deriveStreamSeed(o.jitterSeed, 0x6A69747465720000ULL)); // "jitter"
    std::vector<float> noise(kNoiseSize * kNoiseSize);
    for (float& v : noise) {
      v = static_cast<float>(random.uniform());
    }
    if (s.noiseSeed) {
      glDeleteTextures(1, &s.noiseTex);
      s.noiseTex = createTexture(GL_TEXTURE_2D);
      glTextureParameteri(s.noiseTex, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTextureParameteri(s.noiseTex, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    glTextureStorage2D(s.noiseTex, 1, GL_R32F, kNoiseSize, kNoiseSize);
    glTextureSubImage2D(s.noiseTex, 0, 0, 0, kNoiseSize, kNoiseSize, GL_RED, GL_FLOAT,
                        noise.data());
    s.noiseSeed = o.jitterSeed;
  }
  GlContext::checkErrors("ray caster preparation");
  s.prepared = true;
}

// One draw: the parameter block for this view, then a full-viewport triangle (through a
// reduced-resolution scratch target and a linear blit when the level of detail asks for it).
void VolumeRaycaster::State::drawView(double stepMm, const RaySource& source,
                                      const ViewportPx& target, const VolumeFrame& frame,
                                      int viewIndex, const Framebuffer* geometry) {
  State& s = *this;
  const RaycastOptions& o = s.options;
  if (geometry != nullptr && o.resolutionScale < 1.0) {
    throw InputError(
        "ray casting over scene geometry needs resolutionScale 1: the geometry layer is read "
        "pixel for pixel");
  }
  if (geometry != nullptr && s.geometryProgram == 0) {
    s.geometryProgram = s.cachedProgram(true);
  }
  ViewportPx viewport = target;
  GLint targetFramebuffer = 0;
  const bool reduced = o.resolutionScale < 1.0;
  if (reduced) {
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &targetFramebuffer);
    const int w = std::max(1, static_cast<int>(std::ceil(target.width * o.resolutionScale)));
    const int h = std::max(1, static_cast<int>(std::ceil(target.height * o.resolutionScale)));
    if (!s.scratch || s.scratch->width() < w || s.scratch->height() < h) {
      // Float, whatever the target: X-ray sums above 1 and hit positions must survive.
      s.scratch = std::make_unique<Framebuffer>(w, h, ColourFormat::Rgba32F);
    }
    viewport = {0, 0, w, h};
    s.scratch->bindViewport(0, 0, w, h);
  } else {
    glViewport(target.x, target.y, target.width, target.height);
  }

  const stimuli::VolumeInstance& placed = *s.instance;
  const glm::dmat4 boxToWorld = volumeBoxToWorld(placed, frame.timeS);
  const glm::dvec3 extent = glm::dvec3(s.dims) * s.spacingMm;
  const double angleRad = glm::radians(placed.spinDegPerS * frame.timeS);
  const glm::dmat4 rotation =
      angleRad != 0.0 ? glm::rotate(glm::dmat4(1.0), angleRad, glm::normalize(placed.spinAxis))
                      : glm::dmat4(1.0);
  const double levelScale = std::exp2(static_cast<double>(o.mipLevel));
  const glm::dvec3 levelDims =
      glm::max(glm::dvec3(1.0), glm::floor(glm::dvec3(s.dims) / levelScale));

  RaycastUniforms u;
  u.worldToTex = glm::mat4(glm::inverse(boxToWorld));
  u.invViewProjection = glm::mat4(source.invViewProjection);
  u.localToWorld = glm::mat4(rotation);
  u.extentMm = glm::vec4(glm::vec3(extent), static_cast<float>(stepMm));
  u.viewport = glm::vec4(viewport.x, viewport.y, viewport.width, viewport.height);
  if (source.lightField) {
    u.lfEmitter = glm::vec4(glm::vec3(source.projector.emitterMm), 0.0f);
    u.lfViewer = glm::vec4(glm::vec2(source.projector.viewerYZMm), 0.0f, 0.0f);
    u.lfRect = glm::vec4(source.projector.rectRelativeMm);
  }
  u.background = frame.background;
  u.lighting = {o.lighting.ambient, o.lighting.diffuse, o.lighting.specular, o.lighting.shininess};
  u.params0 = glm::vec4(static_cast<float>(o.isoValue), static_cast<float>(o.earlyTerminationAlpha),
                        static_cast<float>(o.stepVoxels), static_cast<float>(o.mipLevel));
  u.params1 = glm::vec4(static_cast<float>(o.xrayScalePerMm), o.lighting.gradientWeightScalePerMm,
                        o.jitter ? 1.0f : 0.0f, 0.0f);
  u.texelStep = glm::vec4(glm::vec3(1.0 / levelDims), 0.0f);
  const auto n = static_cast<float>(s.table.size());
  const auto m = static_cast<float>(std::min(s.table.size(), kMaxPreintegrationEntries));
  u.tableMap = {(n - 1.0f) / n, 0.5f / n, (m - 1.0f) / m, 0.5f / m};
  const ValueMapping& vm = s.volume.texelMapping();
  u.valueMap = {static_cast<float>(vm.scale), static_cast<float>(vm.offset), 0.0f, 0.0f};
  u.cellScale =
      glm::vec4(glm::vec3(glm::dvec3(s.dims) / static_cast<double>(s.cells.cellVoxels)), 0.0f);
  u.cellDims = glm::ivec4(s.cells.dims, 0);
  u.flags = {source.lightField ? 1 : 0, static_cast<int>(o.classification),
             o.emptySpaceSkipping ? 1 : 0, static_cast<int>(o.gradient)};
  u.flags2 = {static_cast<int>(o.output), o.bisectionSteps, o.lighting.enabled ? 1 : 0, 0};
  const std::uint64_t hash = mix64(o.jitterSeed ^ mix64(static_cast<std::uint64_t>(viewIndex)));
  u.noiseOffset = {static_cast<int>(hash & (kNoiseSize - 1)),
                   static_cast<int>((hash >> 32) & (kNoiseSize - 1)), kNoiseSize - 1, 0};
  u.activeLo = glm::vec4(s.activeLo, 0.0f);
  u.activeHi = glm::vec4(s.activeHi, 0.0f);
  u.mipRange = glm::vec4(s.mipRange, 0.0f, 0.0f);
  glNamedBufferSubData(s.ubo, 0, sizeof(u), &u);

  glUseProgram(geometry != nullptr ? s.geometryProgram : s.program);
  glBindBufferBase(GL_UNIFORM_BUFFER, 0, s.ubo);
  glBindTextureUnit(0, s.volume.values());
  glBindTextureUnit(1, s.volume.hasGradients() ? s.volume.gradients() : s.volume.values());
  glBindTextureUnit(2, s.tableTex);
  glBindTextureUnit(3, s.preintTex);
  glBindTextureUnit(4, s.cellTex);
  glBindTextureUnit(5, s.noiseTex);
  glBindTextureUnit(6, s.correctedTableTex);
  if (geometry != nullptr) {
    glBindTextureUnit(kGeometryColourUnit, geometry->colourTexture());
    glBindTextureUnit(kGeometryDepthUnit, geometry->depthTexture());
  }
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glBindVertexArray(s.vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  if (geometry != nullptr) {
    // The layer is drawn into again for the next view: leave it bound to no unit meanwhile.
    glBindTextureUnit(kGeometryColourUnit, 0);
    glBindTextureUnit(kGeometryDepthUnit, 0);
  }

  if (reduced) {
    glBlitNamedFramebuffer(s.scratch->id(), static_cast<GLuint>(targetFramebuffer), 0, 0,
                           viewport.width, viewport.height, target.x, target.y,
                           target.x + target.width, target.y + target.height, GL_COLOR_BUFFER_BIT,
                           GL_LINEAR);
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(targetFramebuffer));
    glViewport(target.x, target.y, target.width, target.height);
  }
}

void VolumeRaycaster::drawCamera(const CameraMatrices& camera, const ViewportPx& viewport,
                                 const VolumeFrame& frame, int viewIndex,
                                 const Framebuffer* geometry) {
  prepare();
  RaySource source;
  source.invViewProjection = glm::inverse(camera.projection * camera.view);
  state_->drawView(stepMm(), source, viewport, frame, viewIndex, geometry);
}

void VolumeRaycaster::drawLightField(const LightFieldProjectionParams& projector,
                                     const ViewportPx& viewport, const VolumeFrame& frame,
                                     int viewIndex, const Framebuffer* geometry) {
  prepare();
  RaySource source;
  source.lightField = true;
  source.projector = projector;
  state_->drawView(stepMm(), source, viewport, frame, viewIndex, geometry);
}

} // namespace depthcue::renderer
