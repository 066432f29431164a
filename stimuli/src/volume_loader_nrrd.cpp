// NRRD headers (http://teem.sourceforge.net/nrrd/format.html), the subset that holds a 3D
// scalar volume: attached (.nrrd) or detached (.nhdr) data, raw or gzip encoding, one data
// file, a LIST of files, or a printf-style pattern of files.

#include "depthcue/core/error.hpp"
#include "volume_loader_common.hpp"

#include <cmath>
#include <fmt/format.h>
#include <map>

namespace depthcue::stimuli {

using namespace volume_io;

namespace {

struct Field {
  std::string name; // as written, for messages
  std::string value;
  int line = 0;
};

class NrrdHeader {
public:
  explicit NrrdHeader(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }

  void add(std::string name, std::string value, int line) {
    // The format allows "byteskip" for "byte skip" and so on: compare without spaces.
    std::string key;
    for (const char c : lowercase(name)) {
      if (c != ' ') {
        key += c;
      }
    }
    const auto found = fields_.find(key);
    if (found != fields_.end()) {
      throw InputError(fmt::format("{}:{}: field '{}' given twice (first on line {})", file_, line,
                                   name, found->second.line));
    }
    fields_.emplace(key, Field{std::move(name), std::move(value), line});
  }

  const Field* find(const std::string& key) const {
    const auto found = fields_.find(key);
    return found == fields_.end() ? nullptr : &found->second;
  }

  const Field& require(const std::string& key, std::string_view name) const {
    const Field* field = find(key);
    if (field == nullptr) {
      throw InputError(fmt::format("{}: required field '{}' is missing", file_, name));
    }
    return *field;
  }

  std::string where(const Field& field) const {
    return fmt::format("{}:{}: field '{}'", file_, field.line, field.name);
  }

private:
  std::string file_;
  std::map<std::string, Field> fields_;
};

FileType parseType(const NrrdHeader& header, const Field& field) {
  // Every spelling the NRRD format defines for the types we load.
  const std::string t = lowercase(std::string(field.value));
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
      throw InputError(fmt::format("{}: type {} is not supported: depthcue loads 8- and 16-bit "
                                   "integers and float",
                                   header.where(field), shown(field.value)));
    }
  }
  throw InputError(fmt::format("{}: unknown type {}", header.where(field), shown(field.value)));
}

double unitFactor(const NrrdHeader& header, const Field& field, std::string_view unit) {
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
  throw InputError(
      fmt::format("{}: unit {} is not one of mm, cm, m, um", header.where(field), shown(unit)));
}

// The three quoted units of a `units` or `space units` field, as factors to mm.
glm::dvec3 parseUnits(const NrrdHeader& header, const Field& field) {
  std::vector<std::string> units;
  std::string_view v = field.value;
  while (!(v = trim(v)).empty()) {
    if (v.front() != '"') {
      throw InputError(
          fmt::format("{}: units must be quoted, as in \"mm\" \"mm\" \"mm\"", header.where(field)));
    }
    const std::size_t close = v.find('"', 1);
    if (close == std::string_view::npos) {
      throw InputError(fmt::format("{}: unterminated quote", header.where(field)));
    }
    units.emplace_back(v.substr(1, close - 1));
    v.remove_prefix(close + 1);
  }
  if (units.size() != 3) {
    throw InputError(
        fmt::format("{}: expected 3 units, found {}", header.where(field), units.size()));
  }
  return {unitFactor(header, field, units[0]), unitFactor(header, field, units[1]),
          unitFactor(header, field, units[2])};
}

double checkedSpacing(const NrrdHeader& header, const Field& field, double spacing) {
  if (std::isnan(spacing)) {
    return 1.0; // NRRD's "unknown"
  }
  if (!std::isfinite(spacing) || spacing == 0.0) {
    throw InputError(fmt::format("{}: spacing {} is not a finite non-zero number",
                                 header.where(field), spacing));
  }
  return std::fabs(spacing); // a negative spacing only flips the axis' direction
}

glm::dvec3 parseSpacings(const NrrdHeader& header, const Field& field) {
  const auto words = splitWords(field.value);
  if (words.size() != 3) {
    throw InputError(
        fmt::format("{}: expected 3 spacings, found {}", header.where(field), words.size()));
  }
  glm::dvec3 spacing;
  for (int i = 0; i < 3; ++i) {
    const auto v = parseDouble(words[static_cast<std::size_t>(i)]);
    if (!v) {
      throw InputError(fmt::format("{}: {} is not a number", header.where(field),
                                   shown(words[static_cast<std::size_t>(i)])));
    }
    spacing[i] = checkedSpacing(header, field, *v);
  }
  return spacing;
}

// "(1,0,0) (0,1.5,0) (0,0,2)": each axis' spacing is its direction vector's length.
glm::dvec3 parseSpaceDirections(const NrrdHeader& header, const Field& field) {
  std::vector<double> lengths;
  std::string_view v = field.value;
  const auto bad = [&]() {
    return InputError(fmt::format("{}: expected three vectors like (1,0,0), found {}",
                                  header.where(field), shown(field.value)));
  };
  while (!(v = trim(v)).empty()) {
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
      const auto c = parseDouble(trim(inside.substr(0, comma)));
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

int parseSubdim(const NrrdHeader& header, const Field& field, std::string_view word) {
  const auto v = parseInt(word);
  if (!v || *v < 1 || *v > 3) {
    throw InputError(fmt::format("{}: subdimension {} is not between 1 and 3", header.where(field),
                                 shown(word)));
  }
  return static_cast<int>(*v);
}

std::int64_t parseIndex(const NrrdHeader& header, const Field& field, std::string_view word) {
  const auto v = parseInt(word);
  if (!v) {
    throw InputError(fmt::format("{}: {} is not an integer", header.where(field), shown(word)));
  }
  return *v;
}

} // namespace

LoadedVolume loadNrrd(const std::filesystem::path& path) {
  std::ifstream in = openHeader(path);
  NrrdHeader header(path.string());
  HeaderLines lines(in);
  std::string line;
  if (!lines.next(line) || line.size() != 8 || !line.starts_with("NRRD000") || line[7] < '1' ||
      line[7] > '9') {
    throw InputError(fmt::format("{}:1: not a NRRD file: the first line must be NRRD0001 to "
                                 "NRRD0005, found {}",
                                 header.file(), shown(line)));
  }
  std::vector<std::pair<std::string, int>> listed; // "data file: LIST" names and their lines
  bool inList = false;
  while (lines.next(line)) {
    if (line.empty()) {
      break; // the blank line ends the header; attached data follow it
    }
    if (inList) {
      listed.emplace_back(std::string(trim(line)), lines.lineNumber());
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
      throw InputError(fmt::format("{}:{}: malformed header line {} (expected 'field: value')",
                                   header.file(), lines.lineNumber(), shown(line)));
    }
    const std::string value(trim(std::string_view(line).substr(colon + 2)));
    header.add(line.substr(0, colon), value, lines.lineNumber());
    const auto words = splitWords(value);
    inList =
        lowercase(line.substr(0, colon)).find("data") == 0 && !words.empty() && words[0] == "LIST";
  }
  const std::uint64_t headerEnd = lines.offset();

  const Field& dimension = header.require("dimension", "dimension");
  if (parseInt(dimension.value) != std::optional<std::int64_t>(3)) {
    throw InputError(fmt::format("{}: depthcue loads 3D volumes; dimension {} is not supported",
                                 header.where(dimension), shown(dimension.value)));
  }
  DataLayout layout;
  layout.type = parseType(header, header.require("type", "type"));
  const Field& sizes = header.require("sizes", "sizes");
  layout.dims = parseDims(sizes.value, header.where(sizes));

  const Field* spacings = header.find("spacings");
  const Field* directions = header.find("spacedirections");
  if (spacings != nullptr && directions != nullptr) {
    throw InputError(fmt::format("{}: fields 'spacings' and 'space directions' (line {}) "
                                 "exclude each other",
                                 header.where(*spacings), directions->line));
  }
  if (spacings != nullptr) {
    layout.spacingMm = parseSpacings(header, *spacings);
    if (const Field* units = header.find("units")) {
      layout.spacingMm *= parseUnits(header, *units);
    }
  } else if (directions != nullptr) {
    layout.spacingMm = parseSpaceDirections(header, *directions);
    if (const Field* units = header.find("spaceunits")) {
      layout.spacingMm *= parseUnits(header, *units);
    }
  }

  const Field& encoding = header.require("encoding", "encoding");
  const std::string enc = lowercase(encoding.value);
  if (enc == "gzip" || enc == "gz") {
    layout.compression = Compression::Deflate;
  } else if (enc != "raw") {
    throw InputError(fmt::format("{}: encoding {} is not supported (raw, gzip)",
                                 header.where(encoding), shown(encoding.value)));
  }
  if (bytesPerValue(layout.type) > 1) {
    const Field* endian = header.find("endian");
    if (endian == nullptr) {
      throw InputError(fmt::format("{}: required field 'endian' is missing (the data are {})",
                                   header.file(), typeName(layout.type)));
    }
    if (endian->value != "little" && endian->value != "big") {
      throw InputError(fmt::format("{}: {} is neither little nor big", header.where(*endian),
                                   shown(endian->value)));
    }
    layout.bigEndian = endian->value == "big";
  }

  std::int64_t byteSkip = 0;
  if (const Field* skip = header.find("byteskip")) {
    const auto v = parseInt(skip->value);
    if (!v || *v < -1) {
      throw InputError(fmt::format("{}: {} is not an integer of at least -1", header.where(*skip),
                                   shown(skip->value)));
    }
    if (*v == -1 && layout.compression != Compression::None) {
      throw InputError(
          fmt::format("{}: -1 (data at the end) needs raw encoding", header.where(*skip)));
    }
    byteSkip = *v;
  }
  std::uint64_t lineSkip = 0;
  if (const Field* skip = header.find("lineskip")) {
    const auto v = parseInt(skip->value);
    if (!v || *v < 0) {
      throw InputError(fmt::format("{}: {} is not a non-negative integer", header.where(*skip),
                                   shown(skip->value)));
    }
    lineSkip = static_cast<std::uint64_t>(*v);
  }

  const std::uint64_t total = valuesPerFile(layout.dims, 3);
  const auto piece = [&](std::filesystem::path file, std::string label, std::uint64_t values) {
    DataPiece p;
    if (file.is_relative()) {
      file = path.parent_path() / file; // detached data lie beside their header
    }
    p.file = std::move(file);
    p.label = std::move(label);
    p.lineSkip = lineSkip;
    p.byteSkip = byteSkip;
    p.values = values;
    return p;
  };
  const Field* dataFile = header.find("datafile");
  if (dataFile == nullptr) {
    if (lowercase(path.extension().string()) == ".nhdr") {
      throw InputError(fmt::format("{}: required field 'data file' is missing: a detached "
                                   "header (.nhdr) names its data file",
                                   header.file()));
    }
    DataPiece p = piece(path, header.file(), total);
    p.file = path; // the header's own file, not resolved beside itself
    p.startOffset = headerEnd;
    layout.pieces.push_back(std::move(p));
  } else {
    const auto words = splitWords(dataFile->value);
    std::vector<std::pair<std::string, int>> names;
    int subdim = 3;
    if (!words.empty() && words[0] == "LIST") {
      if (words.size() > 2) {
        throw InputError(fmt::format("{}: expected 'LIST [subdim]'", header.where(*dataFile)));
      }
      subdim = words.size() == 2 ? parseSubdim(header, *dataFile, words[1]) : 2;
      names = listed;
    } else if ((words.size() == 4 || words.size() == 5) &&
               words[0].find('%') != std::string_view::npos) {
      subdim = words.size() == 5 ? parseSubdim(header, *dataFile, words[4]) : 2;
      const auto expanded =
          expandFilePattern(words[0], parseIndex(header, *dataFile, words[1]),
                            parseIndex(header, *dataFile, words[2]),
                            parseIndex(header, *dataFile, words[3]), header.where(*dataFile));
      for (const std::string& name : expanded) {
        names.emplace_back(name, dataFile->line);
      }
    } else {
      if (dataFile->value.empty()) {
        throw InputError(fmt::format("{}: no file named", header.where(*dataFile)));
      }
      names.emplace_back(dataFile->value, dataFile->line);
    }
    const std::uint64_t needed = filesNeeded(layout.dims, subdim);
    if (names.size() != needed) {
      throw InputError(
          fmt::format("{}: {} files named, but sizes {} {} {} with {} dimensions per file need {}",
                      header.where(*dataFile), names.size(), layout.dims.x, layout.dims.y,
                      layout.dims.z, subdim, needed));
    }
    for (const auto& [name, nameLine] : names) {
      layout.pieces.push_back(
          piece(name, fmt::format("{}:{}: data file '{}'", header.file(), nameLine, name),
                valuesPerFile(layout.dims, subdim)));
    }
  }
  return readVolume(layout, "nrrd");
}

} // namespace depthcue::stimuli
