#pragma once

// Where the files that come with depthcue are, found when the command runs rather than
// compiled in, so an installed or copied binary and a binary built in another tree find
// them the same way:
//
//   bundled files (protocols/displays, protocols/experiments): $DEPTHCUE_REPOSITORY, else the
//     nearest folder above the executable that holds protocols/displays (a build tree sits
//     inside the repository), else the current folder;
//   shared data (the real CT and MR scans): --data-dir, else $DEPTHCUE_DATA_DIR, else
//     <repository>/../shared/data.

#include "depthcue/app/args.hpp"

#include <filesystem>
#include <string_view>

namespace depthcue::app {

// The repository root as described above.
std::filesystem::path repositoryDir();

// A bundled file by its path inside the repository ("protocols/displays/monitor-2d.xml").
std::filesystem::path bundledFile(std::string_view relative);

// The shared data folder; reads --data-dir from `args`.
std::filesystem::path sharedDataDir(Args& args);

} // namespace depthcue::app
