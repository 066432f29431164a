// MetaImage headers (ITK/VTK's MetaIO, "Key = Value" lines ending with ElementDataFile):
// .mhd with detached data, .mha with LOCAL data after the header; raw or zlib-compressed;
// one data file, a LIST of files, or a printf-style pattern of files.

#include "depthcue/core/error.hpp"
#include "depthcue/core/parse_number.hpp"
#include "depthcue/core/text.hpp"
#include "volume_data_reader.hpp"
#include "volume_file_pattern.hpp"
#include "volume_header.hpp"

#include <fmt/format.h>
#include <map>

namespace depthcue::stimuli {

using namespace volume_io;

namespace {

// MetaIO compares keys without regard to case.
std::string metaKey(std::string_view key) {
  return asciiLowercase(key);
}

// True/False (MetaIO also writes 1/0); absent: `otherwise`.
bool flag(const HeaderMap& header, std::string_view key, bool otherwise) {
  const HeaderEntry* e = header.find(key);
  if (e == nullptr) {
    return otherwise;
  }
  const std::string v = asciiLowercase(e->value);
  if (v == "true" || v == "1") {
    return true;
  }
  if (v == "false" || v == "0") {
    return false;
  }
  throw header.error(*e, fmt::format("{} is neither True nor False", shown(e->value)));
}

FileType parseElementType(const HeaderMap& header, const HeaderEntry& e) {
  static const std::map<std::string, FileType> known = {{"MET_CHAR", FileType::Int8},
                                                        {"MET_UCHAR", FileType::UInt8},
                                                        {"MET_SHORT", FileType::Int16},
                                                        {"MET_USHORT", FileType::UInt16},
                                                        {"MET_FLOAT", FileType::Float32}};
  const auto found = known.find(e.value);
  if (found != known.end()) {
    return found->second;
  }
  if (e.value.starts_with("MET_")) {
    throw header.error(e, fmt::format("{} is not supported: depthcue loads MET_CHAR, MET_UCHAR, "
                                      "MET_SHORT, MET_USHORT and MET_FLOAT",
                                      shown(e.value)));
  }
  throw header.error(e, fmt::format("unknown element type {}", shown(e.value)));
}

glm::dvec3 parseSpacing(const HeaderMap& header, const HeaderEntry& e) {
  const auto words = splitWords(e.value);
  if (words.size() != 3) {
    throw header.error(e, fmt::format("expected 3 spacings, found {}", words.size()));
  }
  glm::dvec3 spacing;
  for (int i = 0; i < 3; ++i) {
    const auto v = parseDouble(words[static_cast<std::size_t>(i)]);
    if (!v || !(*v > 0.0) || *v > 1e300) {
      throw header.error(
          e, fmt::format("{} is not a positive number", shown(words[static_cast<std::size_t>(i)])));
    }
    spacing[i] = *v;
  }
  return spacing;
}

const DataFileForms kMetaDataFile{"LIST [2D]", "DimSize", "needs",
                                  "dimensions per file {} are not between 1 and 3", true};

} // namespace

LoadedVolume loadMetaImage(const std::filesystem::path& path) {
  HeaderLines lines(path);
  HeaderMap header(path.string(), "", metaKey);
  std::string line;
  std::vector<NamedFile> listed;
  bool sawDataFile = false;
  while (lines.next(line)) {
    if (trimmed(line).empty()) {
      continue;
    }
    const std::size_t equals = line.find('=');
    if (equals == std::string::npos || trimmed(line.substr(0, equals)).empty()) {
      throw InputError(
          fmt::format("malformed header line {} (expected 'Key = Value')", shown(line)),
          lines.here());
    }
    const std::string key(trimmed(std::string_view(line).substr(0, equals)));
    header.add(key, std::string(trimmed(std::string_view(line).substr(equals + 1))),
               lines.lineNumber());
    if (metaKey(key) == "elementdatafile") {
      sawDataFile = true;
      break; // always the last line; LOCAL data or a LIST of names follow it
    }
  }
  const std::uint64_t headerEnd = lines.offset();
  if (!sawDataFile) {
    throw InputError("required 'ElementDataFile' is missing (it ends the header)", header.place());
  }
  const HeaderEntry& dataFile = *header.find("ElementDataFile");
  const auto dataWords = splitWords(dataFile.value);
  if (!dataWords.empty() && dataWords[0] == "LIST") {
    while (lines.next(line)) {
      if (!trimmed(line).empty()) {
        addListed(listed, std::string(trimmed(line)), lines.lineNumber(), header, dataFile);
      }
    }
  }

  if (const HeaderEntry* type = header.find("ObjectType");
      type != nullptr && type->value != "Image") {
    throw header.error(*type, fmt::format("{} is not an Image", shown(type->value)));
  }
  const HeaderEntry& ndims = header.require("NDims");
  if (parseInteger(ndims.value) != std::optional<long long>(3)) {
    throw header.error(
        ndims, fmt::format("depthcue loads 3D volumes; {} is not supported", shown(ndims.value)));
  }
  if (const HeaderEntry* channels = header.find("ElementNumberOfChannels");
      channels != nullptr && channels->value != "1") {
    throw header.error(*channels, fmt::format("depthcue loads one value per voxel, not {}",
                                              shown(channels->value)));
  }
  if (!flag(header, "BinaryData", true)) {
    throw InputError("'BinaryData = False' (text data) is not supported", header.place());
  }
  DataLayout layout;
  layout.type = parseElementType(header, header.require("ElementType"));
  const HeaderEntry& dimSize = header.require("DimSize");
  layout.dims = parseDims(dimSize.value, header.where(dimSize));
  if (const HeaderEntry* spacing = header.find("ElementSpacing")) {
    layout.spacingMm = parseSpacing(header, *spacing);
  } else if (const HeaderEntry* size = header.find("ElementSize")) {
    layout.spacingMm = parseSpacing(header, *size);
  }
  if (header.find("BinaryDataByteOrderMSB") != nullptr) {
    layout.bigEndian = flag(header, "BinaryDataByteOrderMSB", false);
  } else {
    layout.bigEndian = flag(header, "ElementByteOrderMSB", false);
  }
  const bool compressed = flag(header, "CompressedData", false);
  layout.compression = compressed ? Compression::Deflate : Compression::None;
  DataPiece like;
  if (const HeaderEntry* e = header.find("HeaderSize")) {
    const auto v = parseInteger(e->value);
    if (!v || *v < -1) {
      throw header.error(*e, fmt::format("{} is not an integer of at least -1", shown(e->value)));
    }
    if (*v == -1 && compressed) {
      throw header.error(*e, "-1 (data at the end) needs uncompressed data");
    }
    like.byteSkip = *v;
  }

  if (dataFile.value == "LOCAL") {
    layout.pieces.push_back(attachedPiece(path, headerEnd, valuesPerFile(layout.dims, 3), like));
  } else {
    layout.pieces = namedPieces(header, dataFile, listed, kMetaDataFile, layout.dims, like, path);
  }
  return readVolume(layout, "metaimage");
}

} // namespace depthcue::stimuli
