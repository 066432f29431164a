#pragma once

// What depthcue::app_gui offers the executable's registry (registry/*.cpp).

#include "benchmark_list.hpp"
#include "command_list.hpp"

#include "depthcue/app/front_ends.hpp"

#include <memory>

namespace depthcue::app {

std::unique_ptr<HumanSessionFrontEnd> makeSubjectWindowFrontEnd();
// A photo through QImageReader, as grey in [0, 1] (Rec. 709 luma of 16-bit RGB).
analysis::GreyImage readPhotoWithQt(const std::filesystem::path& path);

const Command& consoleCommand();
const Command& screensCommand();
const Benchmark& presentationBenchmark();

} // namespace depthcue::app
