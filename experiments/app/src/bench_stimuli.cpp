#include "benchmark_list.hpp"

#include "depthcue/app/bench_support.hpp"
#include "depthcue/stimuli/branch_structure.hpp"
#include "depthcue/stimuli/cylinder_volume.hpp"
#include "depthcue/stimuli/perlin_noise.hpp"

#include <fmt/format.h>
#include <ostream>

namespace depthcue::app {

namespace {

using namespace depthcue::stimuli;

void report(Streams& io, std::string_view name, const Timing& t) {
  io.out << fmt::format("{:<34} median {:9.3f} ms  (min {:.3f}, max {:.3f}, {} runs)\n", name,
                        t.medianMs(), t.minMs(), t.maxMs(), t.runsMs.size());
}

int runStimuliBench(Args& args, Streams& io) {
  args.finish();
  std::size_t sink = 0; // keeps results alive so nothing is optimised away
  for (const int size : {128, 256}) {
    CylinderParams params;
    params.size = size;
    params.seed = 1;
    const Timing t =
        timeRuns(size == 128 ? 9 : 3, [&] { sink += generateCylinderVolume(params).voxelCount(); });
    report(io, fmt::format("cylinder {}^3 uint8, 1 octave", size), t);
  }
  {
    CylinderParams params;
    params.seed = 1;
    params.fractal.octaves = 4;
    const Timing t = timeRuns(5, [&] { sink += generateCylinderVolume(params).voxelCount(); });
    report(io, "cylinder 128^3 uint8, 4 octaves", t);
  }
  {
    std::uint64_t seed = 0;
    const Timing t = timeRuns(21, [&] {
      BranchParams params;
      params.seed = ++seed;
      sink += generateBranches(params).vertices.size();
    });
    report(io, "branches 20 x 1-5, r 0.05", t);
  }
  {
    constexpr int kEvaluations = 2'000'000;
    double acc = 0.0;
    const Timing t = timeRuns(5, [&] {
      for (int i = 0; i < kEvaluations; ++i) {
        const double v = static_cast<double>(i) * 0.001;
        acc += perlinNoise(v, v * 0.7 + 3.1, v * 0.3 + 7.7);
      }
    });
    sink += acc > 1e300 ? 1 : 0;
    report(io, fmt::format("perlin noise x {}", kEvaluations), t);
    io.out << fmt::format("{:<34} {:.1f} million evaluations/s (median)\n", "perlin noise rate",
                          kEvaluations / t.medianMs() / 1000.0);
  }
  io.out << fmt::format("(checksum {})\n", sink);
  return 0;
}

} // namespace

const Benchmark& stimuliBenchmark() {
  static const Benchmark benchmark{
      "stimuli", "cylinder volume, branch structure and Perlin noise generation", runStimuliBench};
  return benchmark;
}

} // namespace depthcue::app
