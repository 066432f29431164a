#include "bench_raycast.hpp"

#include "depthcue/core/parse_number.hpp"

#include "benchmark_list.hpp"

#include "depthcue/protocols/display_description.hpp"
#include "depthcue/protocols/transfer_function_xml.hpp"
#include "depthcue/renderer/gl_context.hpp"
#include "depthcue/stimuli/volume_loader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>
#include <ostream>

namespace depthcue::app::raycastbench {

using namespace depthcue::renderer;

namespace {

constexpr double kDesktopFovDeg = 30.0;
constexpr double kDesktopPixelMm = 0.25;

// Box entry/exit of a world-space ray (slab test in box coordinates), length in mm.
double chordMm(const glm::dmat4& worldToBox, const glm::dvec3& o, const glm::dvec3& d, double tMin,
               double tMax) {
  const glm::dvec3 ob(worldToBox * glm::dvec4(o, 1.0));
  const glm::dvec3 db(glm::dmat3(worldToBox) * d);
  double t0 = tMin;
  double t1 = tMax;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(db[a]) < 1e-300) {
      if (ob[a] < 0.0 || ob[a] > 1.0) {
        return 0.0;
      }
      continue;
    }
    double ta = -ob[a] / db[a];
    double tb = (1.0 - ob[a]) / db[a];
    if (ta > tb) {
      std::swap(ta, tb);
    }
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t1 > t0 ? t1 - t0 : 0.0;
}

void countRays(Measurement& m, double chord, double stepMm) {
  m.rays += 1.0;
  if (chord > 0.0) {
    m.boxRays += 1.0;
    m.nominalSamples += std::ceil(chord / stepMm);
  }
}

void scaleToHeight(stimuli::VolumeInstance& instance, double heightMm) {
  const glm::dvec3 extent = instance.volume.extentMm();
  const double scale = 0.8 * heightMm / std::max({extent.x, extent.y, extent.z});
  instance.volume.spacingMm *= scale;
  instance.centreMm = glm::dvec3(0.0);
}

} // namespace

stimuli::VolumeInstance loadBenchVolume(const std::string& spec) {
  stimuli::VolumeInstance instance;
  if (spec.starts_with("generated:")) {
    const std::string_view digits = std::string_view(spec).substr(10);
    const auto parsed = parseInteger(digits);
    if (!parsed || *parsed < 8 || *parsed > 1024) {
      throw UsageError(fmt::format(
          "depthcue bench: --volume '{}': expected generated:N with N in [8, 1024]", spec));
    }
    // Nested shells with a soft core: most voxels empty, like a scan in air.
    auto& v = instance.volume;
    const auto n = static_cast<int>(*parsed);
    v.dims = glm::uvec3(static_cast<unsigned>(n));
    std::vector<std::uint8_t> voxels(v.voxelCount(), 0);
    std::size_t i = 0;
    for (int z = 0; z < n; ++z) {
      for (int y = 0; y < n; ++y) {
        for (int x = 0; x < n; ++x, ++i) {
          const glm::dvec3 p = (glm::dvec3(x, y, z) + 0.5) / static_cast<double>(n) - 0.5;
          const double r = glm::length(p * glm::dvec3(1.0, 1.2, 1.4));
          const double shell = std::exp(-std::pow((r - 0.38) / 0.02, 2.0));
          const double core =
              r < 0.3 ? 0.35 + 0.15 * std::sin(40.0 * p.x) * std::sin(30.0 * p.y) : 0.0;
          voxels[i] =
              static_cast<std::uint8_t>(std::clamp(255.0 * std::max(shell, core), 0.0, 255.0));
        }
      }
    }
    v.voxels = std::move(voxels);
    return instance;
  }
  instance.volume = stimuli::loadVolume(spec);
  return instance;
}

TransferFunction benchTransferFunction(const std::optional<std::string>& path) {
  if (path) {
    return transferFunctionFromFile(protocols::loadTransferFunction(*path));
  }
  TransferFunction f; // soft tissue faint and warm, dense material opaque and white
  f.points = {{0.0, {0.0, 0.0, 0.0, 0.0}},
              {0.08, {0.6, 0.3, 0.2, 0.0}},
              {0.25, {0.9, 0.6, 0.4, 0.03}},
              {0.45, {1.0, 0.9, 0.8, 0.3}},
              {1.0, {1.0, 1.0, 1.0, 0.9}}};
  return f;
}

Measurement measure(const std::string& display, stimuli::VolumeInstance instance,
                    const TransferFunction& function, const RaycastOptions& options, int frames) {
  Measurement m;
  VolumeRaycaster raycaster;
  const VolumeFrame frame{};
  if (display.starts_with("desktop:")) {
    const std::string_view size = std::string_view(display).substr(8);
    const auto x = size.find('x');
    // Whole numbers on both sides of the 'x' (12ax34 is not 12 by 34).
    const auto wide = x == std::string_view::npos ? std::nullopt : parseInteger(size.substr(0, x));
    const auto high = x == std::string_view::npos ? std::nullopt : parseInteger(size.substr(x + 1));
    const bool ok = wide && high && *wide > 0 && *high > 0 && *wide <= 8192 && *high <= 8192;
    const int w = ok ? static_cast<int>(*wide) : 0;
    const int h = ok ? static_cast<int>(*high) : 0;
    if (!ok) {
      throw UsageError(
          fmt::format("depthcue bench: --display '{}': expected desktop:WxH", display));
    }
    protocols::MonitorDisplay monitor;
    monitor.widthPx = w;
    monitor.heightPx = h;
    monitor.widthMm = w * kDesktopPixelMm;
    monitor.heightMm = h * kDesktopPixelMm;
    monitor.viewingDistanceMm =
        monitor.heightMm / 2.0 / std::tan(glm::radians(kDesktopFovDeg / 2.0));
    scaleToHeight(instance, monitor.heightMm);
    const CameraMatrices camera = monitorCamera(monitor, {}, {10.0, 100000.0});
    raycaster.setVolume(instance);
    raycaster.setTransferFunction(function);
    raycaster.setOptions(options);
    Framebuffer target(w, h);
    target.bind();
    m.timing = timeRuns(frames, [&] {
      raycaster.drawCamera(camera, {0, 0, w, h}, frame, 0);
      glFinish();
    });
    const glm::dmat4 worldToBox = glm::inverse(volumeBoxToWorld(instance, 0.0));
    const glm::dmat4 inv = glm::inverse(camera.projection * camera.view);
    for (int py = 0; py < h; ++py) {
      for (int px = 0; px < w; ++px) {
        const glm::dvec2 ndc((px + 0.5) / w * 2.0 - 1.0, (py + 0.5) / h * 2.0 - 1.0);
        const glm::dvec4 n = inv * glm::dvec4(ndc, -1.0, 1.0);
        const glm::dvec4 f = inv * glm::dvec4(ndc, 1.0, 1.0);
        const glm::dvec3 o = glm::dvec3(n) / n.w;
        const glm::dvec3 far = glm::dvec3(f) / f.w;
        countRays(m, chordMm(worldToBox, o, glm::normalize(far - o), 0.0, glm::length(far - o)),
                  raycaster.stepMm());
      }
    }
    const glm::dvec3 s = instance.volume.spacingMm;
    m.description = fmt::format("desktop {}x{}, perspective, vertical field of view {} deg", w, h,
                                kDesktopFovDeg);
    m.vtkSetup = fmt::format(
        "vtk-setup: width={} height={} view-angle-deg={} distance-mm={:.17g} spacing-mm={:.17g},"
        "{:.17g},{:.17g} sample-distance-mm={:.17g}",
        w, h, kDesktopFovDeg, monitor.viewingDistanceMm, s.x, s.y, s.z, raycaster.stepMm());
    return m;
  }
  const protocols::DisplayDescription description = protocols::loadDisplay(display);
  const protocols::LightFieldDisplay* lightField = description.lightField();
  if (lightField == nullptr) {
    throw UsageError(
        fmt::format("depthcue bench: --display '{}': bench raycast takes a light field display "
                    "file or desktop:WxH (this file is a {})",
                    display, protocols::displayKindName(description.kind())));
  }
  scaleToHeight(instance, lightField->screenHeightMm);
  raycaster.setVolume(instance);
  raycaster.setTransferFunction(function);
  raycaster.setOptions(options);
  VolumeLightFieldRenderer renderer(*lightField);
  m.timing = timeRuns(frames, [&] { renderer.draw(raycaster, frame); });
  const glm::dmat4 worldToBox = glm::inverse(volumeBoxToWorld(instance, 0.0));
  for (int p = 0; p < renderer.projectorCount(); ++p) {
    const auto params = lightFieldProjectionParams(*lightField, p);
    for (int py = 0; py < params.heightPx; ++py) {
      for (int px = 0; px < params.widthPx; ++px) {
        const glm::dvec2 ndc((px + 0.5) / params.widthPx * 2.0 - 1.0,
                             (py + 0.5) / params.heightPx * 2.0 - 1.0);
        const LightFieldRay ray = lightFieldRay(params, screenPointFromNdc(params, ndc));
        const double tMin = params.viewerYZMm.y / ray.direction.z;
        const double tMax = params.emitterMm.z / ray.direction.z;
        countRays(m, chordMm(worldToBox, ray.originMm, ray.direction, tMin, tMax),
                  raycaster.stepMm());
      }
    }
  }
  m.description = fmt::format("light field '{}', {} views of {}x{}", description.name(),
                              renderer.projectorCount(), renderer.layout().viewWidthPx,
                              renderer.layout().viewHeightPx);
  return m;
}

} // namespace depthcue::app::raycastbench

namespace depthcue::app {

namespace {

using namespace depthcue::renderer;
using namespace depthcue::app::raycastbench;

std::optional<Classification> parseClassification(std::string_view name) {
  if (name == "post") {
    return Classification::PostClassified;
  }
  if (name == "pre") {
    return Classification::PreIntegrated;
  }
  if (name == "white") {
    return Classification::WhiteTimesValue;
  }
  return std::nullopt;
}

int runRaycastBench(Args& args, Streams& io) {
  const auto volumePath = args.option("volume");
  const std::string modeName = args.option("mode").value_or("dvr");
  const std::string display = args.option("display").value_or("desktop:1280x1024");
  const long long frames = args.integer("frames").value_or(5);
  const double step = args.number("step").value_or(1.0);
  const std::string classification = args.option("classification").value_or("post");
  const auto tfPath = args.option("tf");
  const bool noSkipping = args.flag("no-skipping");
  const bool shade = args.flag("shade");
  const auto early = args.number("early-termination");
  const auto iso = args.number("iso");
  args.finish();
  if (!volumePath) {
    args.fail("--volume FILE (or generated:N) is required");
  }
  const auto mode = parseCompositingMode(modeName);
  if (!mode) {
    args.fail(
        fmt::format("--mode '{}': expected xray, mip, iso, dvr, dvr-iso or dvr-iso-if", modeName));
  }
  const auto cls = parseClassification(classification);
  if (!cls) {
    args.fail(fmt::format("--classification '{}': expected post, pre or white", classification));
  }
  checkedFrameCount(args, frames, 1000, "--frames {}: expected 1 to 1000");
  RaycastOptions options;
  options.mode = *mode;
  options.classification = *cls;
  options.stepVoxels = step;
  options.emptySpaceSkipping = !noSkipping;
  options.lighting.enabled = shade || *mode == CompositingMode::Iso ||
                             *mode == CompositingMode::DvrIsoEveryStep ||
                             *mode == CompositingMode::DvrIsoIfClause;
  options.earlyTerminationAlpha = early.value_or(options.earlyTerminationAlpha);
  options.isoValue = iso.value_or(0.3);
  validateRaycastOptions(options);

  const stimuli::VolumeInstance instance = loadBenchVolume(*volumePath);
  GlContext context;
  const Measurement m =
      measure(display, instance, benchTransferFunction(tfPath), options, static_cast<int>(frames));
  const auto& v = instance.volume;
  io.out << fmt::format("gl: {} | {}\n", context.info().renderer, context.info().version);
  io.out << fmt::format("volume: {} {}x{}x{}\n", *volumePath, v.dims.x, v.dims.y, v.dims.z);
  io.out << fmt::format("display: {}\n", m.description);
  io.out << fmt::format("mode: {}, classification {}, step {} voxel, skipping {}, shading {}, "
                        "early termination {}\n",
                        compositingModeName(options.mode), classification, step,
                        options.emptySpaceSkipping ? "on" : "off",
                        options.lighting.enabled ? "on" : "off", options.earlyTerminationAlpha);
  const double seconds = m.timing.medianMs() / 1000.0;
  io.out << fmt::format("ms/frame: median {:.2f} (min {:.2f}, max {:.2f}, {} frames)\n",
                        m.timing.medianMs(), m.timing.minMs(), m.timing.maxMs(),
                        m.timing.runsMs.size());
  io.out << fmt::format("rays/s: {:.4g} ({:.0f} rays/frame, {:.0f} entering the volume)\n",
                        m.rays / seconds, m.rays, m.boxRays);
  io.out << fmt::format("samples/s: {:.4g} nominal (chord / step, before empty-space skipping "
                        "and early termination; {:.4g} per frame)\n",
                        m.nominalSamples / seconds, m.nominalSamples);
  if (!m.vtkSetup.empty()) {
    io.out << m.vtkSetup << "\n";
  }
  return 0;
}

} // namespace

const Benchmark& raycastBenchmark() {
  static const Benchmark benchmark{
      "raycast",
      "volume ray casting: --volume FILE|generated:N --mode M --display FILE|desktop:WxH "
      "--frames N",
      runRaycastBench};
  return benchmark;
}

} // namespace depthcue::app
