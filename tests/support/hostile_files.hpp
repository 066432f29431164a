#pragma once

// Inputs a careless or hostile user could hand a reader, made in a test's scratch folder: a
// FIFO, a symlink loop, a directory where a file is expected, and UTF-16 text.

#include "temp_files.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <string>
#include <sys/stat.h>

namespace depthcue::test {

// A FIFO named `name` in `dir`: a reader that opened it blocking would wait forever.
inline std::string makeFifo(const TempDir& dir, const std::string& name) {
  const std::string path = (dir / name).string();
  REQUIRE(::mkfifo(path.c_str(), 0600) == 0);
  return path;
}

// `name` -> loop-`name` -> `name`: opening either fails with ELOOP.
inline std::string makeSymlinkLoop(const TempDir& dir, const std::string& name) {
  std::filesystem::create_symlink(dir / ("loop-" + name), dir / name);
  std::filesystem::create_symlink(dir / name, dir / ("loop-" + name));
  return (dir / name).string();
}

// A directory named like the file a reader expects.
inline std::string makeDirectory(const TempDir& dir, const std::string& name) {
  std::filesystem::create_directory(dir / name);
  return (dir / name).string();
}

// ASCII `text` as UTF-16LE with a byte-order mark, as Windows editors save "Unicode".
inline std::string utf16le(const std::string& text) {
  std::string wide = "\xFF\xFE";
  for (const char c : text) {
    wide.push_back(c);
    wide.push_back('\0');
  }
  return wide;
}

} // namespace depthcue::test
