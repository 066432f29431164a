#include "benchmark_list.hpp"

#if DEPTHCUE_WITH_GUI
#include "front_ends_gui.hpp"
#endif

#include <vector>

namespace depthcue::app {

std::span<const Benchmark> benchmarks() {
  static const std::vector<Benchmark> list = {
    analyzeBenchmark(),
    displayBenchmark(),
    observersBenchmark(),
#if DEPTHCUE_WITH_GUI
    presentationBenchmark(), // frame pacing of a real window
#endif
    raycastBenchmark(),
    stimuliBenchmark(),
    tableBenchmark(),
    volumesBenchmark(),
  };
  return list;
}

} // namespace depthcue::app
