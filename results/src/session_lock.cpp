#include "depthcue/results/session_lock.hpp"

#include "depthcue/core/error.hpp"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fcntl.h>
#include <fmt/format.h>
#include <string>
#include <sys/file.h>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>
#include <utility>

namespace depthcue::results {

namespace fs = std::filesystem;

namespace {

// The holder's PID as its lock file says, or "unknown": a holder that has just taken the lock
// may not have written it yet, so an empty file is read again for a short while.
std::string holderPid(int fd) {
  for (int attempt = 0; attempt < 20; ++attempt) {
    char buffer[32] = {};
    const ssize_t n = ::pread(fd, buffer, sizeof(buffer) - 1, 0);
    if (n > 0) {
      std::string text(buffer, static_cast<std::size_t>(n));
      while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) {
        text.pop_back();
      }
      if (!text.empty() && text.find_first_not_of("0123456789") == std::string::npos) {
        return text;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return "unknown";
}

// Whether `fd` is still the file at `path`: a holder removes its lock file before it lets go,
// so a process that opened the file before that removal and locked it after holds a lock on
// a file nobody else will ever open, and must open the path again.
bool stillAtPath(int fd, const fs::path& path) {
  struct stat opened {};
  struct stat named {};
  return ::fstat(fd, &opened) == 0 && ::stat(path.c_str(), &named) == 0 &&
         opened.st_dev == named.st_dev && opened.st_ino == named.st_ino;
}

IoError inUse(const fs::path& sessionFile, const std::string& pid) {
  return IoError(fmt::format("{}: in use by another depthcue session (pid {}); wait for it to "
                             "end, or stop that process, before running this session again",
                             sessionFile.string(), pid));
}

} // namespace

fs::path SessionLock::lockFileFor(const fs::path& sessionFile) {
  fs::path p = sessionFile;
  p += ".lock";
  return p;
}

SessionLock::SessionLock(fs::path lockFile, int fd) : lockFile_(std::move(lockFile)), fd_(fd) {}

SessionLock::SessionLock(SessionLock&& other) noexcept
    : lockFile_(std::move(other.lockFile_)), fd_(std::exchange(other.fd_, -1)) {}

SessionLock& SessionLock::operator=(SessionLock&& other) noexcept {
  if (this != &other) {
    release();
    lockFile_ = std::move(other.lockFile_);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

SessionLock::~SessionLock() {
  release();
}

void SessionLock::release() noexcept {
  if (fd_ < 0) {
    return;
  }
  // Removed while still locked, so nobody can lock this file and believe it current.
  ::unlink(lockFile_.c_str());
  ::close(fd_);
  fd_ = -1;
}

std::optional<SessionLock> SessionLock::tryAcquire(const fs::path& sessionFile) {
  const fs::path lockFile = lockFileFor(sessionFile);
  for (;;) {
    const int fd = ::open(lockFile.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
      // A missing folder reads as the session file missing, as it did before there was a lock.
      if (errno == ENOENT) {
        throw IoError(
            fmt::format("{}: cannot open: {}", sessionFile.string(), std::strerror(errno)));
      }
      throw IoError(fmt::format("{}: cannot create: {}", lockFile.string(), std::strerror(errno)));
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int why = errno;
      ::close(fd);
      if (why == EWOULDBLOCK) {
        return std::nullopt;
      }
      throw IoError(fmt::format("{}: cannot lock: {}", lockFile.string(), std::strerror(why)));
    }
    if (!stillAtPath(fd, lockFile)) {
      ::close(fd);
      continue;
    }
    SessionLock lock(lockFile, fd);
    const std::string pid = fmt::format("{}\n", ::getpid());
    if (::ftruncate(fd, 0) != 0 ||
        ::pwrite(fd, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
      throw IoError(fmt::format("{}: cannot write: {}", lockFile.string(), std::strerror(errno)));
    }
    return lock;
  }
}

SessionLock SessionLock::acquire(const fs::path& sessionFile) {
  for (;;) {
    if (std::optional<SessionLock> lock = tryAcquire(sessionFile)) {
      return std::move(*lock);
    }
    // Busy: read the holder's PID from the file it holds. It may have let go meanwhile (the
    // file is gone), and then the lock is worth another try.
    const fs::path lockFile = lockFileFor(sessionFile);
    const int fd = ::open(lockFile.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
      continue;
    }
    const bool held = ::flock(fd, LOCK_SH | LOCK_NB) != 0;
    const std::string pid = held ? holderPid(fd) : std::string();
    ::close(fd);
    if (held) {
      throw inUse(sessionFile, pid);
    }
  }
}

} // namespace depthcue::results
