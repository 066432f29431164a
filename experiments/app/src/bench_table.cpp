#include "bench_raycast.hpp"

#include "benchmark_list.hpp"

#include "depthcue/app/data_paths.hpp"
#include "depthcue/renderer/gl_context.hpp"

#include <filesystem>
#include <fmt/format.h>
#include <ostream>

namespace depthcue::app {

namespace {

using namespace depthcue::renderer;
using namespace depthcue::app::raycastbench;

struct Row {
  const char* name;
  const char* study; // the study's frame rates, light field / desktop (table 4.1)
  RaycastOptions options;
};

std::vector<Row> tableRows() {
  RaycastOptions base;
  base.stepVoxels = 1.0;
  base.isoValue = 0.3;
  std::vector<Row> rows;
  RaycastOptions o = base;
  o.mode = CompositingMode::XRay;
  o.lighting.enabled = false;
  o.xrayScalePerMm = 1.0 / 256.0;
  rows.push_back({"X-ray", "1.4 / 18", o});
  o = base;
  o.mode = CompositingMode::Mip;
  o.lighting.enabled = false;
  rows.push_back({"MIP", "1.0 / 15", o});
  o = base;
  o.mode = CompositingMode::Iso;
  rows.push_back({"ISO surface", "1.6 / 18", o});
  o = base;
  o.mode = CompositingMode::Dvr;
  o.classification = Classification::PreIntegrated;
  rows.push_back({"DVR", "0.4 / 15", o});
  o.mode = CompositingMode::DvrIsoIfClause;
  rows.push_back({"DVR and ISO with if", "0.87 / 15", o});
  o.mode = CompositingMode::DvrIsoEveryStep;
  o.gradient = GradientSource::ShaderOpacity;
  rows.push_back({"DVR and ISO, shader gradients", "0.4 / 8", o});
  return rows;
}

int runTableBench(Args& args, Streams& io) {
  const std::string volumePath =
      args.option("volume").value_or((sharedDataDir(args) / "volumes" / "embryo.nrrd").string());
  const std::string lightField =
      args.option("light-field").value_or(bundledFile("protocols/displays/holovizio-96.xml"));
  const std::string desktop = args.option("desktop").value_or("desktop:1280x1024");
  const long long frames = args.integer("frames").value_or(3);
  const auto tfPath = args.option("tf");
  args.finish();
  checkedFrameCount(args, frames, 100, "--frames {}: expected 1 to 100");
  if (!volumePath.starts_with("generated:") && !std::filesystem::exists(volumePath)) {
    args.fail(fmt::format("--volume '{}': no such file (run from the repository root, or give "
                          "--volume FILE or generated:256)",
                          volumePath));
  }
  const stimuli::VolumeInstance instance = loadBenchVolume(volumePath);
  const TransferFunction function = benchTransferFunction(tfPath);
  GlContext context;
  const auto& v = instance.volume;
  io.out << fmt::format("gl: {} | {}\n", context.info().renderer, context.info().version);
  io.out << fmt::format("volume: {} {}x{}x{}, step 1 voxel, {} timed frames per cell (median)\n",
                        volumePath, v.dims.x, v.dims.y, v.dims.z, frames);
  io.out << fmt::format("{:<30} {:>22} {:>22}   {}\n", "method", "light field fps (ms)",
                        "desktop fps (ms)", "study fps (8800 GTX) LF / desktop");
  std::string lfDescription;
  std::string desktopDescription;
  for (const Row& row : tableRows()) {
    const Measurement lf =
        measure(lightField, instance, function, row.options, static_cast<int>(frames));
    const Measurement dt =
        measure(desktop, instance, function, row.options, static_cast<int>(frames));
    io.out << fmt::format("{:<30} {:>10.3f} ({:>8.1f}) {:>10.3f} ({:>8.1f})   {}\n", row.name,
                          1000.0 / lf.timing.medianMs(), lf.timing.medianMs(),
                          1000.0 / dt.timing.medianMs(), dt.timing.medianMs(), row.study);
    io.out.flush();
    lfDescription = lf.description;
    desktopDescription = dt.description;
  }
  // What was measured, as the measurement describes it (not what the defaults would be).
  io.out << fmt::format("columns: {} ({}); {}; volume scaled to 0.8 x the screen "
                        "height\n",
                        lfDescription, lightField, desktopDescription);
  return 0;
}

} // namespace

const Benchmark& tableBenchmark() {
  static const Benchmark benchmark{
      "table",
      "the study's frame-rate table: six ray-casting methods on the light field and a "
      "1280x1024 desktop",
      runTableBench};
  return benchmark;
}

} // namespace depthcue::app
