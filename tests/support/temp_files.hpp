#pragma once

// THE scratch folder of the tests: a fresh temporary directory, removed afterwards, for tests
// that read and write real files.

#include "file_bytes.hpp"

#include <filesystem>
#include <random>
#include <string>

namespace depthcue::test {

class TempDir {
public:
  // <temp>/depthcue-<name>-<random>: the name says which test left it, should one be left.
  explicit TempDir(const std::string& name = "test") {
    std::random_device seed;
    path_ = std::filesystem::temp_directory_path() /
            ("depthcue-" + name + "-" + std::to_string(seed()) + std::to_string(seed()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  // The path of `name` in this folder.
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

  // Writes `bytes` verbatim (binary, so CRLF and BOM stay as given) and returns the path.
  std::string write(const std::string& name, const std::string& bytes) const {
    const std::filesystem::path file = path_ / name;
    writeBytes(file, bytes);
    return file.string();
  }

  // `text` with every "<this folder>/" taken out, so a message quotes its files by name only.
  std::string withoutPath(std::string text) const {
    const std::string prefix = (path_ / "").string();
    for (auto at = text.find(prefix); at != std::string::npos; at = text.find(prefix, at)) {
      text.erase(at, prefix.size());
    }
    return text;
  }

private:
  std::filesystem::path path_;
};

} // namespace depthcue::test
