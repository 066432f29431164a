#pragma once

// Crash-safe writing of one session's result CSV (columns: result_schema.hpp).
//
// - A session file is never overwritten, and neither is its sidecar STEM.json: both are
//   created with O_EXCL (the sidecar empty, for the session to fill). create() refuses a path
//   where either exists, and createUnique() picks the first stem free for both, STEM,
//   STEM-2, STEM-3, ...
// - The writer holds the file's SessionLock (session_lock.hpp) for its whole life, from
//   before the file is created or read: no second process can write the same session.
// - The header is written and fsync'ed (file and folder) before create() returns; each row is
//   one write() of the whole record followed by fsync() before appendRow() returns, so a
//   process killed at any moment (kill -9) leaves every returned row on disk and at most a
//   partial last record.
// - resume() reads a file back, drops a torn last record (one without its final line break,
//   or with an unterminated quote) by truncating the file to its last complete record, and
//   appends after it.

#include "depthcue/results/session_lock.hpp"

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace depthcue::results {

struct TrialRecord;

// A session file read back: its header and its complete rows.
struct SessionFileContents {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t completeBytes = 0; // length of the header and the complete rows
  std::size_t tornBytes = 0;     // bytes of a torn last record after them (0: none)
};

// Reads a session file without changing it. Throws IoError when it cannot be read and
// InputError "FILE:LINE: ..." when the complete part is not valid CSV with the header's
// field count.
SessionFileContents readSessionFile(const std::filesystem::path& path);

class SessionWriter {
public:
  // Creates `path` with `header`, and its sidecar empty; IoError "PATH: already exists; a
  // session file is never overwritten (continue it with --resume PATH)" when it exists,
  // "SIDECAR: already exists; ..." when the sidecar does, the in-use error of SessionLock
  // when another process holds the path.
  static SessionWriter create(const std::filesystem::path& path,
                              std::span<const std::string> header);
  // Creates the first one of DIR/STEM.csv, DIR/STEM-2.csv, ... whose sidecar (.json) does
  // not exist either and that no other process holds, with its sidecar empty (the folder is
  // created).
  static SessionWriter createUnique(const std::filesystem::path& directory, const std::string& stem,
                                    std::span<const std::string> header);
  // Opens an existing session file for appending after its last complete row; the torn tail,
  // if any, is cut off first. The lock is taken before the file is read (the in-use error of
  // SessionLock when another process holds it). InputError "PATH: header differs from this
  // protocol's result columns: ..." when the header is not `header`. The rows read are in
  // `contents`.
  static SessionWriter resume(const std::filesystem::path& path,
                              std::span<const std::string> header, SessionFileContents& contents);
  // The same for contents already read and checked (checkResume, resume.hpp: a session checks
  // subject, protocol and seeds before anything changes the file) under `lock`, the path's
  // lock taken before they were read: checks the header again, then cuts the torn tail and
  // opens for appending.
  static SessionWriter resumeChecked(const std::filesystem::path& path,
                                     std::span<const std::string> header,
                                     const SessionFileContents& contents, SessionLock lock);

  SessionWriter(SessionWriter&& other) noexcept;
  SessionWriter& operator=(SessionWriter&& other) noexcept;
  SessionWriter(const SessionWriter&) = delete;
  SessionWriter& operator=(const SessionWriter&) = delete;
  ~SessionWriter();

  // Writes one row (exactly as many fields as the header) and syncs it to disk. An empty
  // string is a missing value. Throws IoError when the write or the sync fails.
  void appendRow(std::span<const std::string> fields);
  // Writes `record` as a row (toRow, by the names of the header) the same way.
  void append(const TrialRecord& record);

  const std::filesystem::path& path() const { return path_; }
  std::size_t rowsWritten() const { return rows_; } // rows in the file, resumed ones included

private:
  SessionWriter(std::filesystem::path path, int fd, std::span<const std::string> header,
                std::size_t rows, SessionLock lock);
  void writeAll(const std::string& bytes);

  std::filesystem::path path_;
  int fd_ = -1;
  std::vector<std::string> header_;
  std::size_t rows_ = 0;
  SessionLock lock_; // released after fd_ is closed (members outlive the destructor's body)
};

} // namespace depthcue::results
