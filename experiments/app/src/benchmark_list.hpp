#pragma once

#include "depthcue/app/command.hpp"

#include <span>
#include <string_view>

namespace depthcue::app {

// One `depthcue bench <name>` case.
struct Benchmark {
  std::string_view name;
  std::string_view summary;
  int (*run)(Args& args, Streams& io);
};

// Every benchmark, in the order `depthcue bench --list` shows them (benchmark_list.cpp).
std::span<const Benchmark> benchmarks();

// Each benchmark's definition, one per src/bench_<name>.cpp.
const Benchmark& analyzeBenchmark();
const Benchmark& displayBenchmark();
const Benchmark& observersBenchmark();
const Benchmark& raycastBenchmark();
const Benchmark& stimuliBenchmark();
const Benchmark& tableBenchmark();
const Benchmark& volumesBenchmark();

} // namespace depthcue::app
