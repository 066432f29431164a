#include "benchmark_list.hpp"

#include "depthcue/app/bench_support.hpp"
#include "depthcue/app/data_paths.hpp"
#include "depthcue/stimuli/volume_loader.hpp"

#include <filesystem>
#include <fmt/format.h>
#include <ostream>

namespace depthcue::app {

namespace {

// The real scans in the shared data folder's volumes/ (see data_paths.hpp: --data-dir,
// $DEPTHCUE_DATA_DIR, or beside the repository).
int runVolumesBench(Args& args, Streams& io) {
  const std::filesystem::path dir = sharedDataDir(args) / "volumes";
  args.finish();
  std::size_t sink = 0;
  int loaded = 0;
  for (const char* name : {"headsq/quarter.nhdr", "embryo.nrrd", "HeadMRVolume.mhd"}) {
    const std::filesystem::path file = dir / name;
    if (!std::filesystem::exists(file)) {
      io.out << fmt::format("{:<24} skipped: {} not found\n", name, file.string());
      continue;
    }
    const stimuli::LoadedVolume volume = stimuli::loadVolumeFile(file);
    const Timing t = timeRuns(9, [&] { sink += stimuli::loadVolume(file).voxelCount(); });
    const double megabytes = static_cast<double>(stimuli::voxelMemoryBytes(volume.volume)) / 1e6;
    const std::string dims =
        fmt::format("{}x{}x{}", volume.volume.dims.x, volume.volume.dims.y, volume.volume.dims.z);
    io.out << fmt::format("{:<20} {:<12} {:<6} median {:8.3f} ms  (min {:.3f}, max {:.3f}, "
                          "{} runs)  {:.0f} MB/s\n",
                          name, dims, volume.info.fileValueType, t.medianMs(), t.minMs(), t.maxMs(),
                          t.runsMs.size(), megabytes / (t.medianMs() / 1000.0));
    ++loaded;
  }
  io.out << fmt::format("(checksum {})\n", sink);
  return loaded > 0 ? 0 : 1;
}

} // namespace

const Benchmark& volumesBenchmark() {
  static const Benchmark benchmark{
      "volumes", "loading the real NRRD, multi-file NRRD and MetaImage scans", runVolumesBench};
  return benchmark;
}

} // namespace depthcue::app
