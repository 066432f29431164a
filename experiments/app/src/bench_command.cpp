#include "benchmark_list.hpp"
#include "command_list.hpp"

#include "depthcue/app/bench_support.hpp"

#include <fmt/format.h>
#include <ostream>

namespace depthcue::app {

namespace {

int runBench(Args& args, Streams& io) {
  if (args.flag("list") || args.empty()) {
    args.finish();
    for (const Benchmark& b : benchmarks()) {
      io.out << fmt::format("{:<12}  {}\n", b.name, b.summary);
    }
    return 0;
  }
  const std::string name = args.positional("benchmark name");
  for (const Benchmark& b : benchmarks()) {
    if (b.name == name) {
      io.out << fmt::format("machine: {}\n", machineDescription());
      return b.run(args, io);
    }
  }
  std::string known;
  for (const Benchmark& b : benchmarks()) {
    known += known.empty() ? std::string(b.name) : ", " + std::string(b.name);
  }
  args.fail(fmt::format("unknown benchmark '{}' (known: {})", name, known));
}

} // namespace

const Command& benchCommand() {
  static const Command command{
      "bench", "run a benchmark and print medians with the machine it ran on",
      "usage: depthcue bench <name> [options]\n"
      "       depthcue bench --list\n\n"
      "Runs one benchmark and prints its timings (median, min, max of repeated runs) and the\n"
      "machine. Use 'depthcue bench --list' for the names.\n",
      runBench};
  return command;
}

} // namespace depthcue::app
