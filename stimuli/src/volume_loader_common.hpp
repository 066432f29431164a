#pragma once

// Private to the volume loaders: the layout a header describes, the one reader that turns it
// into voxels, and small parsing helpers shared by the NRRD and MetaImage headers.

#include "depthcue/stimuli/volume_loader.hpp"

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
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
  std::string label;             // names it in errors: "head.nhdr:9: data file 'head.17'"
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
// growing the buffer only as data decompress (compressed), and converts to VolumeData.
LoadedVolume readVolume(const DataLayout& layout, std::string format);

// Reads a header line by line, counting lines and the bytes consumed (attached data follow).
class HeaderLines {
public:
  explicit HeaderLines(std::istream& in) : in_(in) {}
  bool next(std::string& line); // strips a trailing '\r'
  int lineNumber() const { return line_; }
  std::uint64_t offset() const { return offset_; }

private:
  std::istream& in_;
  int line_ = 0;
  std::uint64_t offset_ = 0;
};

// Opens a header file or throws IoError naming it.
std::ifstream openHeader(const std::filesystem::path& path);

std::string_view trim(std::string_view s);
std::vector<std::string_view> splitWords(std::string_view s);
std::string lowercase(std::string_view s);
// Shortens a value quoted in an error message so binary junk never floods the terminal.
std::string shown(std::string_view s);

// Whole-string parses with std::from_chars (locale-independent).
std::optional<std::int64_t> parseInt(std::string_view s);
std::optional<double> parseDouble(std::string_view s);

// Three sizes from the words of `value`; throws InputError "<where>: ..." when a size is not a
// positive integer, not three are given, or the product exceeds kMaxVolumeVoxels.
glm::u32vec3 parseDims(std::string_view value, const std::string& where);

// Expands a printf-style pattern holding exactly one integer conversion (%d, %03d, %i, %u,
// %5d; %% for a literal percent) for each index min, min+step, ... up to max (inclusive).
std::vector<std::string> expandFilePattern(std::string_view pattern, std::int64_t min,
                                           std::int64_t max, std::int64_t step,
                                           const std::string& where);

// Values per file when each file holds the `subdim` fastest axes, and the file count needed.
std::uint64_t valuesPerFile(const glm::u32vec3& dims, int subdim);
std::uint64_t filesNeeded(const glm::u32vec3& dims, int subdim);

} // namespace depthcue::stimuli::volume_io
