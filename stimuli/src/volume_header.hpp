#pragma once

// Private to the volume loaders: reading a text header (NRRD's "field: value" lines,
// MetaImage's "Key = Value" lines) into one map of entries that remember their line, so that
// every error names the file, line and key it is about.

#include "depthcue/core/error.hpp"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <glm/vec3.hpp>
#include <map>
#include <string>
#include <string_view>

namespace depthcue::stimuli::volume_io {

// The longest header line read, in bytes. Every field a volume header needs is a few dozen
// bytes, and a LIST names one file a line; 64 KiB leaves room for long paths and comments
// while a line of junk (a 1 GiB line once held 2 GB) fails before it is held.
inline constexpr std::size_t kMaxHeaderLineBytes = std::size_t{64} << 10;

// The most entries a header may give. NRRD and MetaImage define a few dozen fields; without a
// bound, millions of distinct made-up keys would all be kept.
inline constexpr std::size_t kMaxHeaderEntries = 1024;

// Reads a header file line by line, counting lines and the bytes consumed (attached data
// follow the header in the same file). The file must be a regular file (RegularFile).
class HeaderLines {
public:
  // Opens the file or throws IoError naming it.
  explicit HeaderLines(const std::filesystem::path& path);
  ~HeaderLines();
  HeaderLines(const HeaderLines&) = delete;
  HeaderLines& operator=(const HeaderLines&) = delete;
  // Strips a trailing '\r'; throws InputError at the line when it is longer than
  // kMaxHeaderLineBytes.
  bool next(std::string& line);
  int lineNumber() const { return line_; }
  std::uint64_t offset() const { return offset_; }
  // The line last read: "file:line".
  SourceLocation here() const { return SourceLocation{file_, line_, 0, ""}; }

private:
  std::string file_;
  std::FILE* in_ = nullptr;
  int line_ = 0;
  std::uint64_t offset_ = 0;
};

// Shortens a value quoted in an error message so binary junk never floods the terminal: at
// most 60 characters, unprintable ones as '?', between single quotes.
std::string shown(std::string_view s);

struct HeaderEntry {
  std::string key; // as written, for messages
  std::string value;
  int line = 0;
};

// A header's entries by normalised key; each key may be given once.
class HeaderMap {
public:
  // How a format compares keys ("byte skip" and "byteskip" are one NRRD field).
  using Normalise = std::string (*)(std::string_view key);

  // `noun` comes before a key's name in messages: "field " gives "field 'sizes'", "" gives
  // "'DimSize'".
  HeaderMap(std::string file, std::string noun, Normalise normalise)
      : file_(std::move(file)), noun_(std::move(noun)), normalise_(normalise) {}

  const std::string& file() const { return file_; }
  // The whole file, for what no one line is to blame for.
  SourceLocation place() const { return SourceLocation{file_, 0, 0, ""}; }

  // Throws InputError "file:line: <noun>'key' given twice (first on line N)".
  void add(std::string key, std::string value, int line);
  const HeaderEntry* find(std::string_view key) const;
  // Throws InputError "file: required <noun>'key' is missing" (`key` as the format writes it).
  const HeaderEntry& require(std::string_view key) const;

  // The entry's place: "file:line: <noun>'key'".
  SourceLocation where(const HeaderEntry& entry) const;
  // An InputError at the entry's place.
  InputError error(const HeaderEntry& entry, const std::string& message) const;

private:
  std::string file_;
  std::string noun_;
  Normalise normalise_;
  std::map<std::string, HeaderEntry> entries_;
};

// Three sizes from the words of `value`; throws InputError at `where` when a size is not a
// positive integer, not three are given, or the product exceeds kMaxVolumeVoxels.
glm::u32vec3 parseDims(std::string_view value, const SourceLocation& where);

} // namespace depthcue::stimuli::volume_io
