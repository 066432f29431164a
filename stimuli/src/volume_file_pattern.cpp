#include "volume_file_pattern.hpp"

#include "depthcue/core/parse_number.hpp"
#include "depthcue/core/text.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace depthcue::stimuli::volume_io {

namespace {

// One printf integer conversion: where it sits and how it pads.
struct Conversion {
  std::string prefix;
  std::string suffix;
  bool zeroPad = false;
  bool leftAlign = false;
  int width = 0;
};

// Copies literal text up to the next conversion, turning "%%" into "%"; returns the index of
// the '%' that starts a conversion, or npos.
std::size_t copyLiteral(std::string_view pattern, std::size_t from, std::string& out) {
  std::size_t i = from;
  while (i < pattern.size()) {
    if (pattern[i] == '%') {
      if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
        out += '%';
        i += 2;
        continue;
      }
      return i;
    }
    out += pattern[i++];
  }
  return std::string_view::npos;
}

Conversion parseConversion(std::string_view pattern, const SourceLocation& where) {
  const auto bad = [&]() {
    return InputError(fmt::format("file name pattern {} must hold exactly one integer "
                                  "conversion such as %d or %03d",
                                  shown(pattern)),
                      where);
  };
  Conversion c;
  std::size_t i = copyLiteral(pattern, 0, c.prefix);
  if (i == std::string_view::npos) {
    throw bad();
  }
  ++i;
  while (i < pattern.size() && (pattern[i] == '0' || pattern[i] == '-')) {
    (pattern[i] == '0' ? c.zeroPad : c.leftAlign) = true;
    ++i;
  }
  while (i < pattern.size() && pattern[i] >= '0' && pattern[i] <= '9') {
    c.width = c.width * 10 + (pattern[i] - '0');
    if (c.width > 64) {
      throw bad();
    }
    ++i;
  }
  if (i >= pattern.size() || (pattern[i] != 'd' && pattern[i] != 'i' && pattern[i] != 'u')) {
    throw bad();
  }
  if (copyLiteral(pattern, i + 1, c.suffix) != std::string_view::npos) {
    throw bad(); // a second conversion
  }
  return c;
}

std::string applyConversion(const Conversion& c, std::int64_t index) {
  std::string digits = fmt::format("{}", index < 0 ? -index : index);
  const std::string sign = index < 0 ? "-" : "";
  const std::size_t width = static_cast<std::size_t>(c.width);
  std::string number;
  if (c.leftAlign) {
    number = sign + digits;
    number.resize(std::max(width, number.size()), ' ');
  } else if (c.zeroPad && sign.size() + digits.size() < width) {
    number = sign + std::string(width - sign.size() - digits.size(), '0') + digits;
  } else {
    number = sign + digits;
    if (number.size() < width) {
      number.insert(0, width - number.size(), ' ');
    }
  }
  return c.prefix + number + c.suffix;
}

} // namespace

std::uint64_t patternFileCount(std::int64_t min, std::int64_t max, std::int64_t step,
                               const SourceLocation& where) {
  for (const std::int64_t index : {min, max, step}) {
    if (index < -kMaxPatternIndex || index > kMaxPatternIndex) {
      throw InputError(fmt::format("index {} is beyond +-{}", index, kMaxPatternIndex), where);
    }
  }
  // Within the bound, max - min and every min + k * step fit an int64 with room to spare.
  if (step == 0 || (max != min && (max - min > 0) != (step > 0))) {
    throw InputError(fmt::format("indices {} to {} in steps of {} name no file", min, max, step),
                     where);
  }
  return static_cast<std::uint64_t>((max - min) / step) + 1;
}

std::vector<std::string> expandFilePattern(std::string_view pattern, std::int64_t min,
                                           std::int64_t max, std::int64_t step,
                                           const SourceLocation& where) {
  const Conversion conversion = parseConversion(pattern, where);
  const std::uint64_t count = patternFileCount(min, max, step, where);
  if (count > kMaxDataFiles) {
    throw InputError(fmt::format("indices {} to {} in steps of {} name {} files, more than the {} "
                                 "a volume may have",
                                 min, max, step, count, kMaxDataFiles),
                     where);
  }
  std::vector<std::string> names;
  names.reserve(static_cast<std::size_t>(count));
  for (std::uint64_t k = 0; k < count; ++k) {
    names.push_back(applyConversion(conversion, min + static_cast<std::int64_t>(k) * step));
  }
  return names;
}

void addListed(std::vector<NamedFile>& listed, std::string name, int line, const HeaderMap& header,
               const HeaderEntry& entry) {
  if (listed.size() == kMaxDataFiles) {
    throw InputError(
        fmt::format("LIST names more than the {} files a volume may have", kMaxDataFiles),
        SourceLocation{header.file(), line, 0, header.where(entry).field});
  }
  listed.emplace_back(std::move(name), line);
}

std::uint64_t valuesPerFile(const glm::u32vec3& dims, int subdim) {
  std::uint64_t n = 1;
  for (int i = 0; i < subdim; ++i) {
    n *= dims[i];
  }
  return n;
}

std::uint64_t filesNeeded(const glm::u32vec3& dims, int subdim) {
  std::uint64_t n = 1;
  for (int i = subdim; i < 3; ++i) {
    n *= dims[i];
  }
  return n;
}

DataPiece pieceBeside(const std::filesystem::path& headerPath, std::filesystem::path file,
                      SourceLocation place, std::uint64_t values, const DataPiece& like) {
  DataPiece piece = like;
  if (file.is_relative()) {
    file = headerPath.parent_path() / file; // detached data lie beside their header
  }
  piece.file = std::move(file);
  piece.place = std::move(place);
  piece.values = values;
  return piece;
}

DataPiece attachedPiece(const std::filesystem::path& headerPath, std::uint64_t headerEnd,
                        std::uint64_t values, const DataPiece& like) {
  DataPiece piece = like;
  piece.file = headerPath; // the header's own file, not resolved beside itself
  piece.place = SourceLocation{headerPath.string(), 0, 0, ""};
  piece.startOffset = headerEnd;
  piece.values = values;
  return piece;
}

namespace {

std::int64_t parseIndex(const HeaderMap& header, const HeaderEntry& entry, std::string_view word) {
  const auto v = parseInteger(word);
  if (!v) {
    throw header.error(entry, fmt::format("{} is not an integer", shown(word)));
  }
  return *v;
}

int parseSubdim(const HeaderMap& header, const HeaderEntry& entry, const DataFileForms& forms,
                std::string_view word) {
  if (forms.subdimSuffixD && (word.ends_with("D") || word.ends_with("d"))) {
    word.remove_suffix(1);
  }
  const auto v = parseInteger(word);
  if (!v || *v < 1 || *v > 3) {
    throw header.error(entry, fmt::format(fmt::runtime(forms.subdimError), shown(word)));
  }
  return static_cast<int>(*v);
}

InputError fileCountError(const HeaderMap& header, const HeaderEntry& entry,
                          const DataFileForms& forms, const glm::u32vec3& dims, int subdim,
                          std::uint64_t named) {
  return header.error(entry, fmt::format("{} files named, but {} {} {} {} with {} dimensions per "
                                         "file {} {}",
                                         named, forms.sizesKey, dims.x, dims.y, dims.z, subdim,
                                         forms.sizesNeed, filesNeeded(dims, subdim)));
}

} // namespace

std::vector<DataPiece> namedPieces(const HeaderMap& header, const HeaderEntry& entry,
                                   const std::vector<NamedFile>& listed, const DataFileForms& forms,
                                   const glm::u32vec3& dims, const DataPiece& like,
                                   const std::filesystem::path& headerPath) {
  const auto words = splitWords(entry.value);
  std::vector<NamedFile> names;
  int subdim = 3;
  if (!words.empty() && words[0] == "LIST") {
    if (words.size() > 2) {
      throw header.error(entry, fmt::format("expected '{}'", forms.listForm));
    }
    subdim = words.size() == 2 ? parseSubdim(header, entry, forms, words[1]) : 2;
    names = listed;
  } else if ((words.size() == 4 || words.size() == 5) &&
             words[0].find('%') != std::string_view::npos) {
    const std::int64_t min = parseIndex(header, entry, words[1]);
    const std::int64_t max = parseIndex(header, entry, words[2]);
    const std::int64_t step = parseIndex(header, entry, words[3]);
    subdim = words.size() == 5 ? parseSubdim(header, entry, forms, words[4]) : 2;
    // The count must match before a name is made: a pattern may name millions of files.
    const std::uint64_t count = patternFileCount(min, max, step, header.where(entry));
    if (count != filesNeeded(dims, subdim)) {
      throw fileCountError(header, entry, forms, dims, subdim, count);
    }
    for (std::string& name : expandFilePattern(words[0], min, max, step, header.where(entry))) {
      names.emplace_back(std::move(name), entry.line);
    }
  } else {
    if (entry.value.empty()) {
      throw header.error(entry, "no file named");
    }
    names.emplace_back(entry.value, entry.line);
  }
  if (names.size() != filesNeeded(dims, subdim)) {
    throw fileCountError(header, entry, forms, dims, subdim, names.size());
  }
  std::vector<DataPiece> pieces;
  for (const auto& [name, line] : names) {
    pieces.push_back(
        pieceBeside(headerPath, name,
                    SourceLocation{header.file(), line, 0, fmt::format("data file '{}'", name)},
                    valuesPerFile(dims, subdim), like));
  }
  return pieces;
}

} // namespace depthcue::stimuli::volume_io
