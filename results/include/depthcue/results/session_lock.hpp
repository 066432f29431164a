#pragma once

// The lock that makes one process the only writer of a session file for the session's whole
// life, so that two `run --resume FILE` of one interrupted session cannot both append to it.
//
// The lock is an flock() on a lock file beside the session file, FILE.lock (e.g.
// demo_S01.csv.lock), which holds the holder's process ID as text. A lock file rather than a
// lock on FILE itself because the refusal must name the holder's PID: flock() and OFD locks
// do not report their owner, and a classic fcntl() lock, which does, is dropped as soon as
// the process closes any descriptor of FILE (every read of it would). flock() belongs to the
// open file description, so the kernel releases it when the holder exits in any way, kill -9
// included; a lock file left behind by a killed holder is locked by nobody and is simply
// taken over. The holder removes the lock file when it lets go.

#include <filesystem>
#include <optional>

namespace depthcue::results {

class SessionLock {
public:
  // Locks session file `sessionFile` (which need not exist yet). IoError "FILE: in use by
  // another depthcue session (pid N); ..." when another process holds it; IoError "FILE:
  // cannot open: ..." when the lock file cannot be created beside it.
  static SessionLock acquire(const std::filesystem::path& sessionFile);
  // The same, but nullopt instead of the in-use error (for picking a free session name).
  static std::optional<SessionLock> tryAcquire(const std::filesystem::path& sessionFile);

  // FILE.lock for session file FILE.
  static std::filesystem::path lockFileFor(const std::filesystem::path& sessionFile);

  SessionLock(SessionLock&& other) noexcept;
  SessionLock& operator=(SessionLock&& other) noexcept;
  SessionLock(const SessionLock&) = delete;
  SessionLock& operator=(const SessionLock&) = delete;
  ~SessionLock(); // removes the lock file, then releases the lock

private:
  SessionLock(std::filesystem::path lockFile, int fd);
  void release() noexcept;

  std::filesystem::path lockFile_;
  int fd_ = -1;
};

} // namespace depthcue::results
