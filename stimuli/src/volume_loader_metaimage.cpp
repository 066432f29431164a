// MetaImage headers (ITK/VTK's MetaIO, "Key = Value" lines ending with ElementDataFile):
// .mhd with detached data, .mha with LOCAL data after the header; raw or zlib-compressed;
// one data file, a LIST of files, or a printf-style pattern of files.

#include "depthcue/core/error.hpp"
#include "volume_loader_common.hpp"

#include <fmt/format.h>
#include <map>

namespace depthcue::stimuli {

using namespace volume_io;

namespace {

struct Entry {
  std::string key; // as written
  std::string value;
  int line = 0;
};

class MetaHeader {
public:
  explicit MetaHeader(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }

  void add(std::string key, std::string value, int line) {
    const std::string lower = lowercase(key);
    const auto found = entries_.find(lower);
    if (found != entries_.end()) {
      throw InputError(fmt::format("{}:{}: '{}' given twice (first on line {})", file_, line, key,
                                   found->second.line));
    }
    entries_.emplace(lower, Entry{std::move(key), std::move(value), line});
  }

  const Entry* find(const std::string& lowerKey) const {
    const auto found = entries_.find(lowerKey);
    return found == entries_.end() ? nullptr : &found->second;
  }

  const Entry& require(const std::string& lowerKey, std::string_view key) const {
    const Entry* e = find(lowerKey);
    if (e == nullptr) {
      throw InputError(fmt::format("{}: required '{}' is missing", file_, key));
    }
    return *e;
  }

  std::string where(const Entry& e) const {
    return fmt::format("{}:{}: '{}'", file_, e.line, e.key);
  }

  // True/False (MetaIO also writes 1/0); absent: `otherwise`.
  bool flag(const std::string& lowerKey, bool otherwise) const {
    const Entry* e = find(lowerKey);
    if (e == nullptr) {
      return otherwise;
    }
    const std::string v = lowercase(e->value);
    if (v == "true" || v == "1") {
      return true;
    }
    if (v == "false" || v == "0") {
      return false;
    }
    throw InputError(fmt::format("{}: {} is neither True nor False", where(*e), shown(e->value)));
  }

private:
  std::string file_;
  std::map<std::string, Entry> entries_;
};

FileType parseElementType(const MetaHeader& header, const Entry& e) {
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
    throw InputError(fmt::format("{}: {} is not supported: depthcue loads MET_CHAR, MET_UCHAR, "
                                 "MET_SHORT, MET_USHORT and MET_FLOAT",
                                 header.where(e), shown(e.value)));
  }
  throw InputError(fmt::format("{}: unknown element type {}", header.where(e), shown(e.value)));
}

glm::dvec3 parseSpacing(const MetaHeader& header, const Entry& e) {
  const auto words = splitWords(e.value);
  if (words.size() != 3) {
    throw InputError(
        fmt::format("{}: expected 3 spacings, found {}", header.where(e), words.size()));
  }
  glm::dvec3 spacing;
  for (int i = 0; i < 3; ++i) {
    const auto v = parseDouble(words[static_cast<std::size_t>(i)]);
    if (!v || !(*v > 0.0) || *v > 1e300) {
      throw InputError(fmt::format("{}: {} is not a positive number", header.where(e),
                                   shown(words[static_cast<std::size_t>(i)])));
    }
    spacing[i] = *v;
  }
  return spacing;
}

// "LIST 2D" or "LIST 2": dimensions per file.
int parseSubdim(const MetaHeader& header, const Entry& e, std::string_view word) {
  if (word.ends_with("D") || word.ends_with("d")) {
    word.remove_suffix(1);
  }
  const auto v = parseInt(word);
  if (!v || *v < 1 || *v > 3) {
    throw InputError(fmt::format("{}: dimensions per file {} are not between 1 and 3",
                                 header.where(e), shown(word)));
  }
  return static_cast<int>(*v);
}

} // namespace

LoadedVolume loadMetaImage(const std::filesystem::path& path) {
  std::ifstream in = openHeader(path);
  MetaHeader header(path.string());
  HeaderLines lines(in);
  std::string line;
  std::vector<std::pair<std::string, int>> listed;
  bool sawDataFile = false;
  while (lines.next(line)) {
    if (trim(line).empty()) {
      continue;
    }
    const std::size_t equals = line.find('=');
    if (equals == std::string::npos || trim(line.substr(0, equals)).empty()) {
      throw InputError(fmt::format("{}:{}: malformed header line {} (expected 'Key = Value')",
                                   header.file(), lines.lineNumber(), shown(line)));
    }
    const std::string key(trim(std::string_view(line).substr(0, equals)));
    header.add(key, std::string(trim(std::string_view(line).substr(equals + 1))),
               lines.lineNumber());
    if (lowercase(key) == "elementdatafile") {
      sawDataFile = true;
      break; // always the last line; LOCAL data or a LIST of names follow it
    }
  }
  const std::uint64_t headerEnd = lines.offset();
  if (!sawDataFile) {
    throw InputError(fmt::format("{}: required 'ElementDataFile' is missing (it ends the header)",
                                 header.file()));
  }
  const Entry& dataFile = *header.find("elementdatafile");
  const auto dataWords = splitWords(dataFile.value);
  if (!dataWords.empty() && dataWords[0] == "LIST") {
    while (lines.next(line)) {
      if (!trim(line).empty()) {
        listed.emplace_back(std::string(trim(line)), lines.lineNumber());
      }
    }
  }

  if (const Entry* type = header.find("objecttype"); type != nullptr && type->value != "Image") {
    throw InputError(
        fmt::format("{}: {} is not an Image", header.where(*type), shown(type->value)));
  }
  const Entry& ndims = header.require("ndims", "NDims");
  if (parseInt(ndims.value) != std::optional<std::int64_t>(3)) {
    throw InputError(fmt::format("{}: depthcue loads 3D volumes; {} is not supported",
                                 header.where(ndims), shown(ndims.value)));
  }
  if (const Entry* channels = header.find("elementnumberofchannels");
      channels != nullptr && channels->value != "1") {
    throw InputError(fmt::format("{}: depthcue loads one value per voxel, not {}",
                                 header.where(*channels), shown(channels->value)));
  }
  if (!header.flag("binarydata", true)) {
    throw InputError(
        fmt::format("{}: 'BinaryData = False' (text data) is not supported", header.file()));
  }
  DataLayout layout;
  layout.type = parseElementType(header, header.require("elementtype", "ElementType"));
  const Entry& dimSize = header.require("dimsize", "DimSize");
  layout.dims = parseDims(dimSize.value, header.where(dimSize));
  if (const Entry* spacing = header.find("elementspacing")) {
    layout.spacingMm = parseSpacing(header, *spacing);
  } else if (const Entry* size = header.find("elementsize")) {
    layout.spacingMm = parseSpacing(header, *size);
  }
  if (header.find("binarydatabyteordermsb") != nullptr) {
    layout.bigEndian = header.flag("binarydatabyteordermsb", false);
  } else {
    layout.bigEndian = header.flag("elementbyteordermsb", false);
  }
  const bool compressed = header.flag("compresseddata", false);
  layout.compression = compressed ? Compression::Deflate : Compression::None;
  std::int64_t headerSize = 0;
  if (const Entry* e = header.find("headersize")) {
    const auto v = parseInt(e->value);
    if (!v || *v < -1) {
      throw InputError(fmt::format("{}: {} is not an integer of at least -1", header.where(*e),
                                   shown(e->value)));
    }
    if (*v == -1 && compressed) {
      throw InputError(
          fmt::format("{}: -1 (data at the end) needs uncompressed data", header.where(*e)));
    }
    headerSize = *v;
  }

  const auto piece = [&](std::filesystem::path file, std::string label, std::uint64_t values) {
    DataPiece p;
    if (file.is_relative()) {
      file = path.parent_path() / file;
    }
    p.file = std::move(file);
    p.label = std::move(label);
    p.byteSkip = headerSize;
    p.values = values;
    return p;
  };
  std::vector<std::pair<std::string, int>> names;
  int subdim = 3;
  if (dataFile.value == "LOCAL") {
    DataPiece p = piece(path, header.file(), valuesPerFile(layout.dims, 3));
    p.file = path; // the header's own file, not resolved beside itself
    p.startOffset = headerEnd;
    layout.pieces.push_back(std::move(p));
  } else {
    if (!dataWords.empty() && dataWords[0] == "LIST") {
      if (dataWords.size() > 2) {
        throw InputError(fmt::format("{}: expected 'LIST [2D]'", header.where(dataFile)));
      }
      subdim = dataWords.size() == 2 ? parseSubdim(header, dataFile, dataWords[1]) : 2;
      names = listed;
    } else if ((dataWords.size() == 4 || dataWords.size() == 5) &&
               dataWords[0].find('%') != std::string_view::npos) {
      std::int64_t index[3] = {0, 0, 0};
      for (std::size_t i = 0; i < 3; ++i) {
        const auto v = parseInt(dataWords[i + 1]);
        if (!v) {
          throw InputError(fmt::format("{}: {} is not an integer", header.where(dataFile),
                                       shown(dataWords[i + 1])));
        }
        index[i] = *v;
      }
      subdim = dataWords.size() == 5 ? parseSubdim(header, dataFile, dataWords[4]) : 2;
      for (const std::string& name :
           expandFilePattern(dataWords[0], index[0], index[1], index[2], header.where(dataFile))) {
        names.emplace_back(name, dataFile.line);
      }
    } else {
      if (dataFile.value.empty()) {
        throw InputError(fmt::format("{}: no file named", header.where(dataFile)));
      }
      names.emplace_back(dataFile.value, dataFile.line);
    }
    const std::uint64_t needed = filesNeeded(layout.dims, subdim);
    if (names.size() != needed) {
      throw InputError(fmt::format(
          "{}: {} files named, but DimSize {} {} {} with {} dimensions per file needs {}",
          header.where(dataFile), names.size(), layout.dims.x, layout.dims.y, layout.dims.z, subdim,
          needed));
    }
    for (const auto& [name, nameLine] : names) {
      layout.pieces.push_back(
          piece(name, fmt::format("{}:{}: data file '{}'", header.file(), nameLine, name),
                valuesPerFile(layout.dims, subdim)));
    }
  }
  return readVolume(layout, "metaimage");
}

} // namespace depthcue::stimuli
