#include "depthcue/results/session_writer.hpp"

#include "depthcue/core/atomic_file.hpp"
#include "depthcue/core/error.hpp"
#include "depthcue/core/input_file.hpp"
#include "depthcue/results/csv_field.hpp"
#include "depthcue/results/csv_reader.hpp"
#include "depthcue/results/provenance.hpp"
#include "depthcue/results/resume.hpp"
#include "depthcue/results/trial_record.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>
#include <utility>

namespace depthcue::results {

namespace fs = std::filesystem;

namespace {

std::string errnoText() {
  return std::strerror(errno);
}

// Length of the longest prefix of `text` that ends with a complete CSV record: a line break
// outside quotes. A record torn anywhere (mid-field, inside a quoted field, before its line
// break) lies after it.
std::size_t completePrefixLength(std::string_view text) {
  bool quoted = false;
  std::size_t end = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"') {
      quoted = !quoted; // a doubled quote toggles twice
    } else if (c == '\n' && !quoted) {
      end = i + 1;
    }
  }
  return end;
}

// Creates an empty `path` unless it exists (false then): O_EXCL, so that of two processes
// racing for one name only one wins.
bool createExclusively(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) {
    if (errno == EEXIST) {
      return false;
    }
    throw IoError(fmt::format("{}: cannot create: {}", path.string(), errnoText()));
  }
  ::close(fd);
  return true;
}

// Opens a new session file for appending; -1 when it exists.
int createSessionFile(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0 && errno != EEXIST) {
    throw IoError(fmt::format("{}: cannot create: {}", path.string(), errnoText()));
  }
  return fd;
}

// Creates the sidecar of the session file just created as `fd` at `path`; where the sidecar
// exists already, removes that new session file again and returns false (it is empty, and
// ours: the caller holds its lock).
bool createSidecarOf(const fs::path& path, int fd) {
  try {
    if (createExclusively(sidecarPath(path))) {
      return true;
    }
  } catch (const IoError&) {
    ::close(fd);
    ::unlink(path.c_str());
    throw;
  }
  ::close(fd);
  ::unlink(path.c_str());
  return false;
}

} // namespace

SessionFileContents readSessionFile(const fs::path& path) {
  // Read as every input is: a FIFO or a device named by --resume is refused, not waited on.
  const SourceLocation where{path.string(), 0, 0, ""};
  std::string text = readRegularFile(path, where);
  SessionFileContents contents;
  contents.completeBytes = completePrefixLength(text);
  contents.tornBytes = text.size() - contents.completeBytes;
  text.resize(contents.completeBytes);
  // A torn tail may be anything (a crash can leave zeros there); the rows kept must be text.
  checkTextEncoding(text, where);
  if (text.empty()) {
    throw InputError(
        fmt::format("{}:1: no complete header line; not a session file", path.string()));
  }
  const Table table = parseCsv(std::move(text), path.string());
  contents.header = table.columns();
  contents.rows.reserve(table.rowCount());
  for (std::size_t r = 0; r < table.rowCount(); ++r) {
    std::vector<std::string> row;
    row.reserve(table.columnCount());
    for (std::size_t c = 0; c < table.columnCount(); ++c) {
      row.emplace_back(table.cell(r, c));
    }
    contents.rows.push_back(std::move(row));
  }
  return contents;
}

SessionWriter::SessionWriter(fs::path path, int fd, std::span<const std::string> header,
                             std::size_t rows, SessionLock lock)
    : path_(std::move(path)), fd_(fd), header_(header.begin(), header.end()), rows_(rows),
      lock_(std::move(lock)) {}

SessionWriter::SessionWriter(SessionWriter&& other) noexcept
    : path_(std::move(other.path_)), fd_(std::exchange(other.fd_, -1)),
      header_(std::move(other.header_)), rows_(other.rows_), lock_(std::move(other.lock_)) {}

SessionWriter& SessionWriter::operator=(SessionWriter&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) {
      ::close(fd_);
    }
    path_ = std::move(other.path_);
    fd_ = std::exchange(other.fd_, -1);
    header_ = std::move(other.header_);
    rows_ = other.rows_;
    lock_ = std::move(other.lock_);
  }
  return *this;
}

SessionWriter::~SessionWriter() {
  if (fd_ >= 0) {
    ::close(fd_);
  }
}

SessionWriter SessionWriter::create(const fs::path& path, std::span<const std::string> header) {
  SessionLock lock = SessionLock::acquire(path);
  // O_EXCL makes "never overwrite" atomic: two sessions racing for one name cannot both win.
  const int fd = createSessionFile(path);
  if (fd < 0) {
    throw IoError(fmt::format("{}: already exists; a session file is never overwritten "
                              "(continue it with --resume {})",
                              path.string(), path.string()));
  }
  if (!createSidecarOf(path, fd)) {
    throw IoError(fmt::format("{}: already exists; a session's sidecar is never overwritten "
                              "(choose another session name)",
                              sidecarPath(path).string()));
  }
  SessionWriter writer(path, fd, header, 0, std::move(lock));
  writer.writeAll(csvRecord(header));
  syncDirectory(path.parent_path());
  return writer;
}

SessionWriter SessionWriter::createUnique(const fs::path& directory, const std::string& stem,
                                          std::span<const std::string> header) {
  // The folders this call creates, outermost first: each new entry lives in its parent, so
  // every parent is synced for the new folders (and the file in them) to survive a crash.
  std::vector<fs::path> created;
  for (fs::path p = directory; !p.empty() && !fs::exists(p); p = p.parent_path()) {
    created.insert(created.begin(), p);
    if (p == p.parent_path()) {
      break;
    }
  }
  std::error_code ec;
  fs::create_directories(directory, ec);
  if (ec) {
    throw IoError(fmt::format("{}: cannot create folder: {}", directory.string(), ec.message()));
  }
  for (const fs::path& folder : created) {
    syncDirectory(folder.parent_path());
  }
  for (int n = 1;; ++n) {
    const fs::path candidate =
        directory / (n == 1 ? stem + ".csv" : fmt::format("{}-{}.csv", stem, n));
    // A name another process holds is taken (it may be resuming it); so is one whose CSV or
    // sidecar exists: the pair is one session's, and neither file is ever replaced.
    std::optional<SessionLock> lock = SessionLock::tryAcquire(candidate);
    if (!lock) {
      continue;
    }
    const int fd = createSessionFile(candidate);
    if (fd < 0 || !createSidecarOf(candidate, fd)) {
      continue;
    }
    SessionWriter writer(candidate, fd, header, 0, std::move(*lock));
    writer.writeAll(csvRecord(header));
    syncDirectory(directory);
    return writer;
  }
}

SessionWriter SessionWriter::resume(const fs::path& path, std::span<const std::string> header,
                                    SessionFileContents& contents) {
  SessionLock lock = SessionLock::acquire(path); // before the read: the rows must stay ours
  contents = readSessionFile(path);
  return resumeChecked(path, header, contents, std::move(lock));
}

SessionWriter SessionWriter::resumeChecked(const fs::path& path,
                                           std::span<const std::string> header,
                                           const SessionFileContents& contents, SessionLock lock) {
  checkSessionHeader(path, contents, header);
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) {
    throw IoError(fmt::format("{}: cannot open for appending: {}", path.string(), errnoText()));
  }
  if (contents.tornBytes > 0) {
    // Cut the torn record off so the next row starts on a line of its own.
    if (::ftruncate(fd, static_cast<off_t>(contents.completeBytes)) != 0 || ::fsync(fd) != 0) {
      const std::string why = errnoText();
      ::close(fd);
      throw IoError(fmt::format("{}: cannot cut off the torn last line: {}", path.string(), why));
    }
  }
  return SessionWriter(path, fd, header, contents.rows.size(), std::move(lock));
}

void SessionWriter::writeAll(const std::string& bytes) {
  // One write() for the whole record: a kill between two rows never splits one.
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) {
        continue;
      }
      throw IoError(fmt::format("{}: cannot write: {}", path_.string(), errnoText()));
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd_) != 0) {
    throw IoError(fmt::format("{}: cannot sync to disk: {}", path_.string(), errnoText()));
  }
}

void SessionWriter::appendRow(std::span<const std::string> fields) {
  if (fields.size() != header_.size()) {
    throw InputError(fmt::format("{}: a row of {} fields for {} columns", path_.string(),
                                 fields.size(), header_.size()));
  }
  writeAll(csvRecord(fields));
  ++rows_;
}

void SessionWriter::append(const TrialRecord& record) {
  appendRow(toRow(record, header_));
}

} // namespace depthcue::results
