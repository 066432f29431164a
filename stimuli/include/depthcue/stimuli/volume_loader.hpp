#pragma once

// Loading volume files into VolumeData: NRRD (.nrrd attached, .nhdr detached, raw or gzip
// data, single-file, LIST and printf-pattern multi-file data), MetaImage (.mhd detached,
// .mha LOCAL, raw or zlib data) and the study's RAW + .inf pair.
//
// Voxel types: 8- and 16-bit unsigned integers and 32-bit float are stored as they are.
// Signed integers, which VolumeData has no type for, are stored offset into the unsigned type
// of the same width, losslessly: int16 v is stored as v + 32768 (CT's -1024 HU becomes 31744),
// int8 v as v + 128. The offset is the same for every file, so a transfer function written in
// file units (e.g. Hounsfield units) maps to stored values the same way for every CT.
// VolumeFileInfo::valueOffset carries it back: file value = stored value + valueOffset.
//
// Every problem with a file (truncated data, wrong or unsupported type, impossible sizes, a
// missing data file, a malformed header line) throws InputError naming the file and, where
// there is one, the header line ("head.nhdr:4: field 'sizes': ..."); a header file that
// cannot be opened throws IoError. Sizes are checked against the data files before anything
// as large as the volume is allocated, and nothing is read beyond what a file holds.

#include "depthcue/stimuli/scene.hpp"

#include <filesystem>
#include <string>

namespace depthcue::stimuli {

// What a volume file held, beyond the voxels themselves.
struct VolumeFileInfo {
  std::string format;        // "nrrd", "metaimage" or "raw+inf"
  std::string fileValueType; // the file's type: "int8", "uint8", "int16", "uint16", "float"
  double valueOffset = 0.0;  // file value = stored voxel value + valueOffset (-32768 for int16)
  double minValue = 0.0;     // smallest value present, in file units (NaN voxels ignored)
  double maxValue = 0.0;     // largest value present, in file units
  // Empty when the file states the voxel spacing; otherwise what was assumed and why, one
  // line for the user (RAW + .inf: "spacing not stored in RAW + .inf: 1 mm assumed on every
  // axis").
  std::string spacingNote;
};

struct LoadedVolume {
  VolumeData volume;
  VolumeFileInfo info;
};

// The largest volume accepted, in voxels (2^34, 16 Gi voxels: beyond any GPU's 3D texture).
inline constexpr std::uint64_t kMaxVolumeVoxels = std::uint64_t{1} << 34;

// Loads by extension (case-insensitive): .nrrd/.nhdr, .mhd/.mha, .raw (with .inf beside it;
// naming the .inf loads its .raw). InputError for any other extension.
VolumeData loadVolume(const std::filesystem::path& path);
LoadedVolume loadVolumeFile(const std::filesystem::path& path);

// What the loaded voxels take in memory: the voxel count times 1, 2 or 4 bytes by type.
std::size_t voxelMemoryBytes(const VolumeData& volume);

// NRRD, attached or detached; dimension 3; spacing from `spacings` or the lengths of the
// `space directions` vectors (1 mm where neither is given or a spacing is nan), converted to
// mm from `space units`/`units` (mm, cm, m, um).
LoadedVolume loadNrrd(const std::filesystem::path& path);

// MetaImage: NDims 3, spacing from ElementSpacing (else ElementSize, else 1 mm); byte order
// from BinaryDataByteOrderMSB or ElementByteOrderMSB (little-endian when neither is given,
// as MetaIO writes on every machine we run on).
LoadedVolume loadMetaImage(const std::filesystem::path& path);

// The study's format: `rawPath` holds unsigned bytes alone, x fastest, exactly nx·ny·nz of
// them; the .inf beside it (same name, extension .inf) holds the three dimensions separated
// by white space, as writeRawInf writes them ("nx ny nz\n"). The format stores no spacing:
// it is 1 mm on every axis (the study's volumes are isotropic and its renderer worked in
// voxels), said so in info.spacingNote; set VolumeData::spacingMm afterwards when the real
// spacing is known.
LoadedVolume loadRawInf(const std::filesystem::path& rawPath);

} // namespace depthcue::stimuli
