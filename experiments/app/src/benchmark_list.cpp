#include "benchmark_list.hpp"

#include <vector>

namespace depthcue::app {

std::span<const Benchmark> benchmarks() {
  static const std::vector<Benchmark> list = {
      analyzeBenchmark(), displayBenchmark(), presentationBenchmark(), raycastBenchmark(),
      stimuliBenchmark(), tableBenchmark(),   volumesBenchmark(),
  };
  return list;
}

} // namespace depthcue::app
