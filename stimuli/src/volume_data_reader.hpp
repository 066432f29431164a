#pragma once

// Private to the volume loaders: the layout a header describes (voxel type, byte order,
// compression, the files and where in them the values lie) and the one reader that turns it
// into voxels.

#include "depthcue/core/error.hpp"
#include "depthcue/stimuli/volume_loader.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace depthcue::stimuli::volume_io {

enum class FileType { Int8, UInt8, Int16, UInt16, Float32 };

std::size_t bytesPerValue(FileType type);
const char* typeName(FileType type);

// zlib's inflate detects both gzip (NRRD) and zlib (MetaImage) streams.
enum class Compression { None, Deflate };

// One file's share of the values, in file order (x fastest).
struct DataPiece {
  std::filesystem::path file;
  SourceLocation place;          // names it in errors: "head.nhdr:9: data file 'head.17'"
  std::uint64_t startOffset = 0; // where its data region begins (the end of an attached header)
  std::uint64_t lineSkip = 0;    // lines skipped first (before decompression)
  std::int64_t byteSkip = 0;     // bytes skipped next (after decompression); -1: data at the end
  std::uint64_t values = 0;      // values this file holds
};

struct DataLayout {
  FileType type = FileType::UInt8;
  bool bigEndian = false;
  Compression compression = Compression::None;
  glm::u32vec3 dims{0, 0, 0};
  glm::dvec3 spacingMm{1.0, 1.0, 1.0};
  std::vector<DataPiece> pieces; // their values add up to dims.x·dims.y·dims.z
};

// Reads every piece, checking each file's size before the volume is allocated (raw) or
// growing the buffer only as data decompress (compressed), and converts to VolumeData:
// signed types offset into the unsigned type of their width, multi-byte values assembled in
// the layout's byte order.
LoadedVolume readVolume(const DataLayout& layout, std::string format);

} // namespace depthcue::stimuli::volume_io
