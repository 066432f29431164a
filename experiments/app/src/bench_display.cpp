#include "benchmark_list.hpp"

#include "depthcue/app/bench_support.hpp"
#include "depthcue/app/data_paths.hpp"
#include "depthcue/protocols/display_description.hpp"
#include "depthcue/renderer/display_renderer.hpp"
#include "depthcue/renderer/gl_context.hpp"
#include "depthcue/stimuli/branch_structure.hpp"

#include <fmt/format.h>
#include <ostream>

namespace depthcue::app {

namespace {

// The study's geometric scene: 20 branches of 1–5 lines with a cube at every vertex, in a
// 200 mm cube centred on the screen.
stimuli::Scene benchScene() {
  stimuli::BranchParams params;
  params.seed = 1;
  return stimuli::branchScene(stimuli::generateBranches(params), stimuli::BranchPlacement{});
}

int runDisplayBench(Args& args, Streams& io) {
  const std::string file =
      args.option("display").value_or(bundledFile("protocols/displays/holovizio-96.xml"));
  const long long framesGiven = args.integer("frames").value_or(10);
  args.finish();
  const int frames =
      checkedFrameCount(args, framesGiven, 1000, "--frames must be between 1 and 1000");
  const protocols::DisplayDescription display = protocols::loadDisplay(file);
  if (display.lightField() == nullptr) {
    args.fail(fmt::format("{}: bench display needs a light field display", file));
  }
  const auto& lf = *display.lightField();
  renderer::GlContext context;
  io.out << fmt::format("GL: {} / {} / {}\n", context.info().vendor, context.info().renderer,
                        context.info().version);
  const stimuli::Scene scene = benchScene();

  // Both ways of filling the framelets, measured in the same run on the same scene.
  renderer::RenderOptions options;
  options.lightFieldTarget = renderer::LightFieldTarget::PerView;
  renderer::LightFieldRenderer perView(lf, options);
  const Timing tessellate = timeRuns(3, [&] { perView.setScene(scene); });
  renderer::RenderOptions tiledOptions = options;
  tiledOptions.lightFieldTarget = renderer::LightFieldTarget::FrameletTiles;
  renderer::LightFieldRenderer tiled(lf, tiledOptions);
  tiled.setScene(scene);
  std::size_t checksum = 0;
  const Timing full = timeRuns(frames, [&] { checksum += perView.render().framelets.size(); });
  const Timing naive = timeRuns(frames, [&] { checksum += tiled.render().framelets.size(); });
  const auto layout = renderer::frameletLayoutOf(lf);

  io.out << fmt::format("display: {} ({} projectors of {}x{}, {} framelets of {}x{})\n",
                        display.name(), lf.projectors.size(), layout.viewWidthPx,
                        layout.viewHeightPx, lf.frameletCount(), layout.widthPx, layout.heightPx);
  io.out << fmt::format("scene: {} polylines, {} boxes (20 branches, seed 1)\n",
                        scene.polylines.size(), scene.boxes.size());
  io.out << fmt::format(
      "tessellate + upload (edge splitting for all projectors): median {:.2f} ms\n",
      tessellate.medianMs());
  io.out << fmt::format("render + read back + pack one {}-view frame (default, one view-sized "
                        "target per projector): median {:.1f} ms (min {:.1f}, max {:.1f}, {} "
                        "frames) = {:.2f} 3D frames/s\n",
                        lf.projectors.size(), full.medianMs(), full.minMs(), full.maxMs(), frames,
                        1000.0 / full.medianMs());
  io.out << fmt::format("alternative, 16 views drawn into framelet-sized tiles:  median {:.1f} ms "
                        "(min {:.1f}, max {:.1f})\n",
                        naive.medianMs(), naive.minMs(), naive.maxMs());
  io.out << fmt::format("ratio tiles / per-view: {:.2f}x\n", naive.medianMs() / full.medianMs());
  return checksum > 0 ? 0 : 1;
}

} // namespace

const Benchmark& displayBenchmark() {
  static const Benchmark benchmark{
      "display", "render and pack one full 96-view light field frame of the branch scene",
      runDisplayBench};
  return benchmark;
}

} // namespace depthcue::app
