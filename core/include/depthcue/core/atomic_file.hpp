#pragma once

// Writing a file so that a crash never leaves a half-written file under the final name: the
// bytes go to a temporary file in the destination folder (unique per process and call), which
// is flushed to disk, renamed into place, and the folder itself is synced so the rename
// survives a power loss too.

#include "depthcue/core/error.hpp"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <string>
#include <string_view>
#include <unistd.h>

namespace depthcue {

namespace detail {

[[noreturn]] inline void atomicWriteFailed(const std::filesystem::path& path, int error) {
  throw IoError(path.string() + ": cannot write: " + std::strerror(error));
}

// fsync of `folder`: 0, or the errno of the call that failed.
inline int fsyncFolder(const std::filesystem::path& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) {
    return errno;
  }
  const int syncError = ::fsync(fd) == 0 ? 0 : errno;
  const int closeError = ::close(fd) == 0 ? 0 : errno;
  return syncError != 0 ? syncError : closeError; // the first failure is the one to report
}

// fsync of the folder holding `path`, so the directory entry of the rename is durable.
inline int syncFolderOf(const std::filesystem::path& path) {
  return fsyncFolder(path.has_parent_path() ? path.parent_path() : std::filesystem::path("."));
}

} // namespace detail

// The pieces, for writers that rename several files into place together (RAW + .inf):

// A temporary name beside `path`, unique per process (pid) and per call (a counter), so
// concurrent writers in other processes or threads never share one. Same folder, so the
// rename is atomic.
inline std::string atomicTemporaryName(const std::filesystem::path& path) {
  static std::atomic<unsigned long> counter{0};
  return path.string() + ".tmp-" + std::to_string(static_cast<long>(::getpid())) + "-" +
         std::to_string(counter.fetch_add(1));
}

// Writes `bytes` to `temp` and fsyncs it; on failure removes it and throws IoError naming
// `path` (the file the user asked for).
inline void writeTemporaryFile(const std::string& temp, const std::filesystem::path& path,
                               std::string_view bytes) {
  std::FILE* file = std::fopen(temp.c_str(), "wb");
  if (file == nullptr) {
    detail::atomicWriteFailed(path, errno);
  }
  const bool wrote = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
  const bool flushed = wrote && std::fflush(file) == 0 && ::fsync(::fileno(file)) == 0;
  int error = errno;
  const bool closed = std::fclose(file) == 0;
  if (flushed && !closed) {
    error = errno;
  }
  if (!flushed || !closed) {
    std::remove(temp.c_str());
    detail::atomicWriteFailed(path, error);
  }
}

// Renames `temp` to `path` and fsyncs the folder; on failure removes `temp` and throws.
inline void renameIntoPlace(const std::string& temp, const std::filesystem::path& path) {
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    std::remove(temp.c_str());
    detail::atomicWriteFailed(path, error);
  }
  if (const int error = detail::syncFolderOf(path); error != 0) {
    detail::atomicWriteFailed(path, error);
  }
}

// fsync of a folder (empty: the current one), so a new or renamed entry in it survives a crash;
// IoError "FOLDER: cannot sync folder: REASON" on failure.
inline void syncDirectory(const std::filesystem::path& directory) {
  const std::filesystem::path folder = directory.empty() ? std::filesystem::path(".") : directory;
  if (const int error = detail::fsyncFolder(folder); error != 0) {
    throw IoError(folder.string() + ": cannot sync folder: " + std::strerror(error));
  }
}

// Writes `bytes` to `path` atomically; throws IoError "PATH: cannot write: REASON" and leaves
// no temporary file behind on failure.
inline void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes) {
  const std::string temp = atomicTemporaryName(path);
  writeTemporaryFile(temp, path, bytes);
  renameIntoPlace(temp, path);
}

} // namespace depthcue
