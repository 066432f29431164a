#pragma once

// Shared set-up of the ray-casting benchmarks (bench_raycast.cpp, bench_table.cpp): the
// volume, the default transfer function, the desktop and light field framings, and one timed
// measurement with its ray and sample counts.

#include "depthcue/app/bench_support.hpp"
#include "depthcue/renderer/raycast_workload.hpp"
#include "depthcue/renderer/volume_display.hpp"

#include <optional>
#include <string>

namespace depthcue::app::raycastbench {

// "generated:N" (an N³ uint8 test volume) or a volume file.
stimuli::VolumeInstance loadBenchVolume(const std::string& spec);
// A transfer function file, or the default one for CT-like 8-bit data.
renderer::TransferFunction benchTransferFunction(const std::optional<std::string>& path);

struct Measurement {
  Timing timing;
  renderer::RayWorkload workload; // rays, box rays and nominal samples per frame
  std::string description;        // display and framing
  std::string vtkSetup;           // the framing in the form scripts/compare-vtk.py reads
};

// Times `frames` frames (after one warm-up) of `instance` on "desktop:WxH" or a display file.
// The volume is centred on the screen and scaled so its largest side is 0.8 × the screen
// height; desktop views use a 30° vertical field of view.
Measurement measure(const std::string& display, stimuli::VolumeInstance instance,
                    const renderer::TransferFunction& function,
                    const renderer::RaycastOptions& options, int frames);

} // namespace depthcue::app::raycastbench
