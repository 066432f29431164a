#include "benchmark_list.hpp"

#include "depthcue/app/bench_support.hpp"
#include "depthcue/protocols/display_description.hpp"
#include "depthcue/renderer/display_renderer.hpp"
#include "depthcue/renderer/framebuffer.hpp"
#include "depthcue/renderer/gl_context.hpp"
#include "depthcue/renderer/line_splitting.hpp"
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
  const std::string file = args.option("display").value_or(
      std::string(DEPTHCUE_SOURCE_DIR_FOR_BENCH) + "/protocols/displays/holovizio-96.xml");
  const int frames = static_cast<int>(args.integer("frames").value_or(10));
  args.finish();
  if (frames < 1 || frames > 1000) {
    args.fail("--frames must be between 1 and 1000");
  }
  const protocols::DisplayDescription display = protocols::loadDisplay(file);
  if (display.lightField() == nullptr) {
    args.fail(fmt::format("{}: bench display needs a light field display", file));
  }
  const auto& lf = *display.lightField();
  renderer::GlContext context;
  io.out << fmt::format("GL: {} / {} / {}\n", context.info().vendor, context.info().renderer,
                        context.info().version);
  const stimuli::Scene scene = benchScene();

  renderer::RenderOptions options;
  renderer::LightFieldRenderer lightField(lf, options);
  const Timing tessellate = timeRuns(3, [&] { lightField.setScene(scene); });
  std::size_t checksum = 0;
  const Timing full = timeRuns(frames, [&] {
    const auto frame = lightField.render();
    checksum += frame.framelets.size();
  });

  // The peer, measured in the same run: the straightforward way, one 320×240 framebuffer and
  // one readback per projector, framelets packed afterwards from the 96 separate views.
  std::vector<renderer::LightFieldProjectionParams> projectors;
  for (int p = 0; p < static_cast<int>(lf.projectors.size()); ++p) {
    projectors.push_back(renderer::lightFieldProjectionParams(lf, p));
  }
  renderer::GeometryRenderer geometry;
  geometry.upload(renderer::buildGeometryMesh(
      scene, renderer::lightFieldSegments(projectors, renderer::screenErrorMmFromPixels(
                                                          projectors, options.maxSplitErrorPx))));
  const auto layout = renderer::frameletLayoutOf(lf);
  const Timing naive = timeRuns(frames, [&] {
    std::vector<renderer::Image8> views;
    for (const auto& projector : projectors) {
      renderer::Framebuffer target(projector.widthPx, projector.heightPx);
      target.bind();
      glClearColor(0, 0, 0, 1);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      glEnable(GL_DEPTH_TEST);
      geometry.drawLightField(projector);
      views.push_back(target.readRgba8());
    }
    checksum += renderer::packFramelets(views, layout).size();
  });

  io.out << fmt::format("display: {} ({} projectors of {}x{}, {} framelets of {}x{})\n",
                        display.name(), lf.projectors.size(), layout.viewWidthPx,
                        layout.viewHeightPx, lf.frameletCount(), layout.frameWidthPx,
                        layout.frameHeightPx);
  io.out << fmt::format("scene: {} polylines, {} boxes (20 branches, seed 1)\n",
                        scene.polylines.size(), scene.boxes.size());
  io.out << fmt::format(
      "tessellate + upload (edge splitting for all projectors): median {:.2f} ms\n",
      tessellate.medianMs());
  io.out << fmt::format("render + read back + pack one 96-view frame, framelet tiles: median "
                        "{:.1f} ms (min {:.1f}, max {:.1f}, {} frames) = {:.2f} 3D frames/s\n",
                        full.medianMs(), full.minMs(), full.maxMs(), frames,
                        1000.0 / full.medianMs());
  io.out << fmt::format("peer, one framebuffer + readback per view:            median {:.1f} ms "
                        "(min {:.1f}, max {:.1f})\n",
                        naive.medianMs(), naive.minMs(), naive.maxMs());
  io.out << fmt::format("ratio peer / ours: {:.2f}x\n", naive.medianMs() / full.medianMs());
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
