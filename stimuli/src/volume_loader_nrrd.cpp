// NRRD headers (http://teem.sourceforge.net/nrrd/format.html), the subset that holds a 3D
// scalar volume: attached (.nrrd) or detached (.nhdr) data, raw or gzip encoding, one data
// file, a LIST of files, or a printf-style pattern of files.

#include "depthcue/core/error.hpp"
#include "depthcue/core/parse_number.hpp"
#include "depthcue/core/text.hpp"
#include "volume_data_reader.hpp"
#include "volume_file_pattern.hpp"
#include "volume_header.hpp"

#include <cmath>
#include <fmt/format.h>
#include <map>

namespace depthcue::stimuli {

using namespace volume_io;

namespace {

// NRRD compares field names without case or spaces: "byteskip" is "byte skip".
std::string nrrdKey(std::string_view name) {
  std::string key;
  for (const char c : asciiLowercase(name)) {
    if (c != ' ') {
      key += c;
    }
  }
  return key;
}

FileType parseType(const HeaderMap& header, const HeaderEntry& field) {
  // Every spelling the NRRD format defines for the types we load.
  const std::string t = asciiLowercase(field.value);
  static const std::map<std::string, FileType> known = {{"signed char", FileType::Int8},
                                                        {"int8", FileType::Int8},
                                                        {"int8_t", FileType::Int8},
                                                        {"uchar", FileType::UInt8},
                                                        {"unsigned char", FileType::UInt8},
                                                        {"uint8", FileType::UInt8},
                                                        {"uint8_t", FileType::UInt8},
                                                        {"short", FileType::Int16},
                                                        {"short int", FileType::Int16},
                                                        {"signed short", FileType::Int16},
                                                        {"signed short int", FileType::Int16},
                                                        {"int16", FileType::Int16},
                                                        {"int16_t", FileType::Int16},
                                                        {"ushort", FileType::UInt16},
                                                        {"unsigned short", FileType::UInt16},
                                                        {"unsigned short int", FileType::UInt16},
                                                        {"uint16", FileType::UInt16},
                                                        {"uint16_t", FileType::UInt16},
                                                        {"float", FileType::Float32}};
  const auto found = known.find(t);
  if (found != known.end()) {
    return found->second;
  }
  static const char* const unsupported[] = {"int",
                                            "signed int",
                                            "int32",
                                            "int32_t",
                                            "uint",
                                            "unsigned int",
                                            "uint32",
                                            "uint32_t",
                                            "longlong",
                                            "long long",
                                            "long long int",
                                            "signed long long",
                                            "signed long long int",
                                            "int64",
                                            "int64_t",
                                            "ulonglong",
                                            "unsigned long long",
                                            "unsigned long long int",
                                            "uint64",
                                            "uint64_t",
                                            "double",
                                            "block"};
  for (const char* name : unsupported) {
    if (t == name) {
      throw header.error(field,
                         fmt::format("type {} is not supported: depthcue loads 8- and 16-bit "
                                     "integers and float",
                                     shown(field.value)));
    }
  }
  throw header.error(field, fmt::format("unknown type {}", shown(field.value)));
}

double unitFactor(const HeaderMap& header, const HeaderEntry& field, std::string_view unit) {
  if (unit == "mm" || unit.empty()) {
    return 1.0;
  }
  if (unit == "cm") {
    return 10.0;
  }
  if (unit == "m") {
    return 1000.0;
  }
  if (unit == "um" || unit == "micron") {
    return 0.001;
  }
  throw header.error(field, fmt::format("unit {} is not one of mm, cm, m, um", shown(unit)));
}

// The three quoted units of a `units` or `space units` field, as factors to mm.
glm::dvec3 parseUnits(const HeaderMap& header, const HeaderEntry& field) {
  std::vector<std::string> units;
  std::string_view v = field.value;
  while (!(v = trimmed(v)).empty()) {
    if (v.front() != '"') {
      throw header.error(field, "units must be quoted, as in \"mm\" \"mm\" \"mm\"");
    }
    const std::size_t close = v.find('"', 1);
    if (close == std::string_view::npos) {
      throw header.error(field, "unterminated quote");
    }
    units.emplace_back(v.substr(1, close - 1));
    v.remove_prefix(close + 1);
  }
  if (units.size() != 3) {
    throw header.error(field, fmt::format("expected 3 units, found {}", units.size()));
  }
  return {unitFactor(header, field, units[0]), unitFactor(header, field, units[1]),
          unitFactor(header, field, units[2])};
}

double checkedSpacing(const HeaderMap& header, const HeaderEntry& field, double spacing) {
  if (std::isnan(spacing)) {
    return 1.0; // NRRD's "unknown"
  }
  if (!std::isfinite(spacing) || spacing == 0.0) {
    throw header.error(field, fmt::format("spacing {} is not a finite non-zero number", spacing));
  }
  return std::fabs(spacing); // a negative spacing only flips the axis' direction
}

glm::dvec3 parseSpacings(const HeaderMap& header, const HeaderEntry& field) {
  const auto words = splitWords(field.value);
  if (words.size() != 3) {
    throw header.error(field, fmt::format("expected 3 spacings, found {}", words.size()));
  }
  glm::dvec3 spacing;
  for (int i = 0; i < 3; ++i) {
    const std::string_view word = words[static_cast<std::size_t>(i)];
    // NRRD writes an unknown spacing as the word nan; any other value must be a finite number.
    const auto v = asciiLowercase(word) == "nan" ? std::nan("") : parseDouble(word);
    if (!v) {
      throw header.error(
          field, fmt::format("{} is not a number", shown(words[static_cast<std::size_t>(i)])));
    }
    spacing[i] = checkedSpacing(header, field, *v);
  }
  return spacing;
}

// "(1,0,0) (0,1.5,0) (0,0,2)": each axis' spacing is its direction vector's length.
glm::dvec3 parseSpaceDirections(const HeaderMap& header, const HeaderEntry& field) {
  std::vector<double> lengths;
  std::string_view v = field.value;
  const auto bad = [&]() {
    return header.error(
        field, fmt::format("expected three vectors like (1,0,0), found {}", shown(field.value)));
  };
  while (!(v = trimmed(v)).empty()) {
    if (v.starts_with("none")) {
      lengths.push_back(std::nan(""));
      v.remove_prefix(4);
      continue;
    }
    if (v.front() != '(') {
      throw bad();
    }
    const std::size_t close = v.find(')');
    if (close == std::string_view::npos) {
      throw bad();
    }
    std::string_view inside = v.substr(1, close - 1);
    double sum = 0.0;
    int components = 0;
    while (true) {
      const std::size_t comma = inside.find(',');
      const auto c = parseDouble(trimmed(inside.substr(0, comma)));
      if (!c) {
        throw bad();
      }
      sum += *c * *c;
      ++components;
      if (comma == std::string_view::npos) {
        break;
      }
      inside.remove_prefix(comma + 1);
    }
    if (components < 2) {
      throw bad();
    }
    lengths.push_back(std::sqrt(sum));
    v.remove_prefix(close + 1);
  }
  if (lengths.size() != 3) {
    throw bad();
  }
  return {checkedSpacing(header, field, lengths[0]), checkedSpacing(header, field, lengths[1]),
          checkedSpacing(header, field, lengths[2])};
}

const DataFileForms kNrrdDataFile{"LIST [subdim]", "sizes", "need",
                                  "subdimension {} is not between 1 and 3", false};

} // namespace

LoadedVolume loadNrrd(const std::filesystem::path& path) {
  HeaderLines lines(path);
  HeaderMap header(path.string(), "field ", nrrdKey);
  std::string line;
  if (!lines.next(line) || line.size() != 8 || !line.starts_with("NRRD000") || line[7] < '1' ||
      line[7] > '9') {
    throw InputError(fmt::format("not a NRRD file: the first line must be NRRD0001 to NRRD0005, "
                                 "found {}",
                                 shown(line)),
                     SourceLocation{header.file(), 1, 0, ""}); // line 1 even in an empty file
  }
  std::vector<NamedFile> listed; // "data file: LIST" names and their lines
  bool inList = false;
  while (lines.next(line)) {
    if (line.empty()) {
      break; // the blank line ends the header; attached data follow it
    }
    if (inList) {
      addListed(listed, std::string(trimmed(line)), lines.lineNumber(), header,
                *header.find("data file"));
      continue;
    }
    if (line.front() == '#') {
      continue;
    }
    const std::size_t colon = line.find(": ");
    const std::size_t keyValue = line.find(":=");
    if (keyValue != std::string::npos && (colon == std::string::npos || keyValue < colon)) {
      continue; // a key/value pair: free-form metadata
    }
    if (colon == std::string::npos || colon == 0) {
      throw InputError(
          fmt::format("malformed header line {} (expected 'field: value')", shown(line)),
          lines.here());
    }
    const std::string value(trimmed(std::string_view(line).substr(colon + 2)));
    header.add(line.substr(0, colon), value, lines.lineNumber());
    const auto words = splitWords(value);
    // Only the data file field lists files ("data file" or "datafile", any case).
    inList = nrrdKey(line.substr(0, colon)) == nrrdKey("data file") && !words.empty() &&
             words[0] == "LIST";
  }
  const std::uint64_t headerEnd = lines.offset();

  const HeaderEntry& dimension = header.require("dimension");
  if (parseInteger(dimension.value) != std::optional<long long>(3)) {
    throw header.error(dimension,
                       fmt::format("depthcue loads 3D volumes; dimension {} is not supported",
                                   shown(dimension.value)));
  }
  DataLayout layout;
  layout.type = parseType(header, header.require("type"));
  const HeaderEntry& sizes = header.require("sizes");
  layout.dims = parseDims(sizes.value, header.where(sizes));

  const HeaderEntry* spacings = header.find("spacings");
  const HeaderEntry* directions = header.find("spacedirections");
  if (spacings != nullptr && directions != nullptr) {
    throw header.error(*spacings, fmt::format("fields 'spacings' and 'space directions' (line {}) "
                                              "exclude each other",
                                              directions->line));
  }
  if (spacings != nullptr) {
    layout.spacingMm = parseSpacings(header, *spacings);
    if (const HeaderEntry* units = header.find("units")) {
      layout.spacingMm *= parseUnits(header, *units);
    }
  } else if (directions != nullptr) {
    layout.spacingMm = parseSpaceDirections(header, *directions);
    if (const HeaderEntry* units = header.find("spaceunits")) {
      layout.spacingMm *= parseUnits(header, *units);
    }
  }

  const HeaderEntry& encoding = header.require("encoding");
  const std::string enc = asciiLowercase(encoding.value);
  if (enc == "gzip" || enc == "gz") {
    layout.compression = Compression::Deflate;
  } else if (enc != "raw") {
    throw header.error(
        encoding, fmt::format("encoding {} is not supported (raw, gzip)", shown(encoding.value)));
  }
  if (bytesPerValue(layout.type) > 1) {
    const HeaderEntry* endian = header.find("endian");
    if (endian == nullptr) {
      throw InputError(fmt::format("required field 'endian' is missing (the data are {})",
                                   typeName(layout.type)),
                       header.place());
    }
    if (endian->value != "little" && endian->value != "big") {
      throw header.error(*endian,
                         fmt::format("{} is neither little nor big", shown(endian->value)));
    }
    layout.bigEndian = endian->value == "big";
  }

  DataPiece like;
  if (const HeaderEntry* skip = header.find("byteskip")) {
    const auto v = parseInteger(skip->value);
    if (!v || *v < -1) {
      throw header.error(*skip,
                         fmt::format("{} is not an integer of at least -1", shown(skip->value)));
    }
    if (*v == -1 && layout.compression != Compression::None) {
      throw header.error(*skip, "-1 (data at the end) needs raw encoding");
    }
    like.byteSkip = *v;
  }
  if (const HeaderEntry* skip = header.find("lineskip")) {
    const auto v = parseInteger(skip->value);
    if (!v || *v < 0) {
      throw header.error(*skip,
                         fmt::format("{} is not a non-negative integer", shown(skip->value)));
    }
    like.lineSkip = static_cast<std::uint64_t>(*v);
  }

  const HeaderEntry* dataFile = header.find("data file");
  if (dataFile == nullptr) {
    if (asciiLowercase(path.extension().string()) == ".nhdr") {
      throw InputError("required field 'data file' is missing: a detached header (.nhdr) names "
                       "its data file",
                       header.place());
    }
    layout.pieces.push_back(attachedPiece(path, headerEnd, valuesPerFile(layout.dims, 3), like));
  } else {
    layout.pieces = namedPieces(header, *dataFile, listed, kNrrdDataFile, layout.dims, like, path);
  }
  return readVolume(layout, "nrrd");
}

} // namespace depthcue::stimuli
