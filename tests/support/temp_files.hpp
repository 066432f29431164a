#pragma once

// A fresh temporary directory per test, removed afterwards, for tests that read real files.

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace depthcue::test {

class TempDir {
public:
  TempDir() {
    std::random_device seed;
    path_ = std::filesystem::temp_directory_path() /
            ("depthcue-results-test-" + std::to_string(seed()) + std::to_string(seed()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

  // Writes `bytes` verbatim (binary, so CRLF and BOM stay as given) and returns the path.
  std::string write(const std::string& name, const std::string& bytes) const {
    const std::filesystem::path file = path_ / name;
    std::ofstream out(file, std::ios::binary);
    out << bytes;
    return file.string();
  }

private:
  std::filesystem::path path_;
};

} // namespace depthcue::test
