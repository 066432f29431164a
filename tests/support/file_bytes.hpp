#pragma once

// A file's bytes read and written whole, for tests that edit what a run wrote.

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace depthcue::test {

// The file's bytes, verbatim (binary); empty where it cannot be read.
inline std::string readBytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Replaces the file's bytes with `bytes`, verbatim.
inline void writeBytes(const std::filesystem::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
}

} // namespace depthcue::test
