#include "bench_raycast.hpp"

#include "depthcue/core/parse_number.hpp"

#include "benchmark_list.hpp"

#include "depthcue/protocols/display_description.hpp"
#include "depthcue/protocols/transfer_function_xml.hpp"
#include "depthcue/renderer/gl_context.hpp"
#include "depthcue/renderer/raycast_workload.hpp"
#include "depthcue/stimuli/nested_shells_volume.hpp"
#include "depthcue/stimuli/volume_loader.hpp"

#include <fmt/format.h>
#include <ostream>

namespace depthcue::app::raycastbench {

using namespace depthcue::renderer;

stimuli::VolumeInstance loadBenchVolume(const std::string& spec) {
  stimuli::VolumeInstance instance;
  if (spec.starts_with("generated:")) {
    const std::string_view digits = std::string_view(spec).substr(10);
    const auto parsed = parseInteger(digits);
    if (!parsed || *parsed < 8 || *parsed > 1024) {
      throw UsageError(fmt::format(
          "depthcue bench: --volume '{}': expected generated:N with N in [8, 1024]", spec));
    }
    instance.volume = stimuli::nestedShellsVolume(static_cast<int>(*parsed));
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
    const protocols::MonitorDisplay monitor = benchDesktopMonitor(w, h);
    fitVolumeToScreenHeight(instance, monitor.heightMm);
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
    m.workload = monitorRayWorkload(camera, w, h, instance, raycaster.stepMm());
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
  fitVolumeToScreenHeight(instance, lightField->screenHeightMm);
  raycaster.setVolume(instance);
  raycaster.setTransferFunction(function);
  raycaster.setOptions(options);
  VolumeLightFieldRenderer renderer(*lightField);
  m.timing = timeRuns(frames, [&] { renderer.draw(raycaster, frame); });
  m.workload = lightFieldRayWorkload(*lightField, instance, raycaster.stepMm());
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
                        m.workload.rays / seconds, m.workload.rays, m.workload.boxRays);
  io.out << fmt::format("samples/s: {:.4g} nominal (chord / step, before empty-space skipping "
                        "and early termination; {:.4g} per frame)\n",
                        m.workload.nominalSamples / seconds, m.workload.nominalSamples);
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
