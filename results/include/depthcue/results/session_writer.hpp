#pragma once

// Crash-safe writing of one session's result CSV (columns: result_schema.hpp).
//
// - A session file is never overwritten: create() refuses an existing path (O_EXCL), and
//   createUnique() picks the first free name STEM.csv, STEM-2.csv, STEM-3.csv, ...
// - The header is written and fsync'ed (file and folder) before create() returns; each row is
//   one write() of the whole record followed by fsync() before appendRow() returns, so a
//   process killed at any moment (kill -9) leaves every returned row on disk and at most a
//   partial last record.
// - resume() reads a file back, drops a torn last record (one without its final line break,
//   or with an unterminated quote) by truncating the file to its last complete record, and
//   appends after it.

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
  // Creates `path` with `header`; IoError "PATH: already exists; a session file is never
  // overwritten (continue it with --resume PATH)" when it exists.
  static SessionWriter create(const std::filesystem::path& path,
                              std::span<const std::string> header);
  // Creates the first free one of DIR/STEM.csv, DIR/STEM-2.csv, ... (the folder is created).
  static SessionWriter createUnique(const std::filesystem::path& directory, const std::string& stem,
                                    std::span<const std::string> header);
  // Opens an existing session file for appending after its last complete row; the torn tail,
  // if any, is cut off first. InputError "PATH: header differs from this protocol's result
  // columns: ..." when the header is not `header`. The rows read are in `contents`.
  static SessionWriter resume(const std::filesystem::path& path,
                              std::span<const std::string> header, SessionFileContents& contents);
  // The same for contents already read and checked (checkResume, resume.hpp: a session checks
  // subject, protocol and seeds before anything changes the file): checks the header again,
  // then cuts the torn tail and opens for appending.
  static SessionWriter resumeChecked(const std::filesystem::path& path,
                                     std::span<const std::string> header,
                                     const SessionFileContents& contents);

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
                std::size_t rows);
  void writeAll(const std::string& bytes);

  std::filesystem::path path_;
  int fd_ = -1;
  std::vector<std::string> header_;
  std::size_t rows_ = 0;
};

} // namespace depthcue::results
