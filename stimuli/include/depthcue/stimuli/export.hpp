#pragma once

// Writing stimuli to files. Every write goes to a temporary name in the destination folder
// and is renamed into place only when complete (depthcue/core/atomic_file.hpp), so a crash
// never leaves a half-written file under the final name. The scene JSON: scene_json.hpp.

#include "depthcue/stimuli/branch_structure.hpp"
#include "depthcue/stimuli/rectangle_pair.hpp"
#include "depthcue/stimuli/scene.hpp"

#include <filesystem>
#include <string>
#include <string_view>

namespace depthcue::stimuli {

// NRRD 0004, raw little-endian data, with sizes, spacings and units "mm".
std::string nrrdBytes(const VolumeData& volume);
void writeNrrd(const std::filesystem::path& path, const VolumeData& volume);

// The study's format: FILE.raw holds the unsigned bytes alone, x fastest; FILE.inf beside it
// holds the three dimensions as "nx ny nz\n". Only 8-bit volumes (the study read unsigned
// bytes only; InputError otherwise). The .inf is renamed into place last: a RAW file without
// its .inf is never loaded.
void writeRawInf(const std::filesystem::path& rawPath, const VolumeData& volume);

// JSON of a branch structure: vertices, lines, branches, target, truth, unplaced count,
// parameters and the digest of the scene it produces.
std::string branchesJson(const BranchStructure& structure, const BranchParams& params,
                         std::uint64_t digest);

// JSON of a rectangle pair (`depthcue stimulus rectangles`): digest, seed, front side, whether
// the size was compensated, the widths and gap, and both rectangles (numbers in mm).
std::string rectanglePairJson(const RectanglePair& pair, const RectanglePairParams& params);

} // namespace depthcue::stimuli
