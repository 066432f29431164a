#pragma once

// Opening a file that a user named as an input (a protocol, a display, a results CSV, a
// scene, a volume header or its data): it must be a regular file. A FIFO would block the
// reader forever and /dev/zero would feed it without end, so both are refused with one line,
// "FILE: not a regular file (a FIFO)".
//
// The file is opened first, with O_NONBLOCK so that opening a FIFO returns at once, and the
// open descriptor is checked with fstat: what is checked is what is read, so no one can swap
// a FIFO in between (stat-then-open would leave that window open).

#include "depthcue/core/error.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <string>
#include <string_view>
#include <sys/stat.h>
#include <unistd.h>

namespace depthcue {

// What a non-regular file is, for the message: "a FIFO", "a directory", ...
inline const char* fileKindName(mode_t mode) {
  if (S_ISDIR(mode)) {
    return "a directory";
  }
  if (S_ISFIFO(mode)) {
    return "a FIFO";
  }
  if (S_ISCHR(mode)) {
    return "a character device";
  }
  if (S_ISBLK(mode)) {
    return "a block device";
  }
  if (S_ISSOCK(mode)) {
    return "a socket";
  }
  return "not a file";
}

// A regular file open for reading; owns its descriptor.
class RegularFile {
public:
  // Opens `path` or throws IoError at `where`: `cannotOpen` (by default "cannot open:
  // <reason>") where it cannot be opened, "not a regular file (a FIFO)" where it is
  // something else than a regular file.
  RegularFile(const std::filesystem::path& path, const SourceLocation& where,
              const std::string& cannotOpen = {})
      : fd_(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)) {
    if (fd_ < 0) {
      throw IoError(cannotOpen.empty() ? "cannot open: " + std::string(std::strerror(errno))
                                       : cannotOpen,
                    where);
    }
    struct stat info {};
    if (::fstat(fd_, &info) != 0) {
      const int code = errno;
      ::close(fd_);
      throw IoError("cannot open: " + std::string(std::strerror(code)), where);
    }
    if (!S_ISREG(info.st_mode)) {
      ::close(fd_);
      throw IoError(std::string("not a regular file (") + fileKindName(info.st_mode) + ")", where);
    }
    size_ = static_cast<std::uint64_t>(info.st_size);
    // Reads from a regular file never wait anyway; clear the flag so none is ever surprised.
    ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) & ~O_NONBLOCK);
  }
  // Opens `path`, naming the file alone in errors.
  explicit RegularFile(const std::filesystem::path& path)
      : RegularFile(path, SourceLocation{path.string(), 0, 0, ""}) {}
  ~RegularFile() {
    if (fd_ >= 0) {
      ::close(fd_);
    }
  }
  RegularFile(const RegularFile&) = delete;
  RegularFile& operator=(const RegularFile&) = delete;

  int fd() const { return fd_; }
  // The size when opened.
  std::uint64_t size() const { return size_; }

  // Hands the descriptor to stdio (the FILE owns it from then on); null where that fails.
  std::FILE* releaseToStdio() {
    std::FILE* file = ::fdopen(fd_, "rb");
    if (file != nullptr) {
      fd_ = -1;
    }
    return file;
  }

  // The whole file from the start; throws IoError "cannot read: <reason>" at `where`. Reads
  // until end of file, so a file that grew since it was opened is read whole.
  std::string readAll(const SourceLocation& where) const {
    std::string text(static_cast<std::size_t>(size_) + 1, '\0');
    std::size_t have = 0;
    for (;;) {
      if (have == text.size()) {
        text.resize(text.size() * 2);
      }
      const ssize_t got = ::read(fd_, text.data() + have, text.size() - have);
      if (got < 0) {
        if (errno == EINTR) {
          continue;
        }
        throw IoError("cannot read: " + std::string(std::strerror(errno)), where);
      }
      if (got == 0) {
        break;
      }
      have += static_cast<std::size_t>(got);
    }
    text.resize(have);
    return text;
  }

private:
  int fd_;
  std::uint64_t size_ = 0;
};

// The whole of the regular file `path`; errors as RegularFile's and readAll's, at `where`.
inline std::string readRegularFile(const std::filesystem::path& path, const SourceLocation& where) {
  return RegularFile(path, where).readAll(where);
}

// Refuses what a text input (a protocol, a display, a CSV, a scene) must not be: UTF-16 or
// UTF-32, which every reader would otherwise misread as a puzzling syntax error at column 2,
// and text with NUL bytes, which is a binary file or a damaged one (a crash can leave a
// block of zeros in a file) and which readers would otherwise keep inside a cell or a name.
// A UTF-8 byte-order mark is allowed. Throws InputError at `where`, with the line and column
// of the first NUL byte (counted from where.line where `text` is a part starting on that line).
inline void checkTextEncoding(std::string_view text, const SourceLocation& where) {
  struct Mark {
    std::string_view bytes;
    const char* encoding;
  };
  // UTF-32 first: its little-endian mark begins with UTF-16's.
  static constexpr Mark kMarks[] = {{std::string_view("\xFF\xFE\0\0", 4), "UTF-32"},
                                    {std::string_view("\0\0\xFE\xFF", 4), "UTF-32"},
                                    {"\xFF\xFE", "UTF-16"},
                                    {"\xFE\xFF", "UTF-16"}};
  for (const Mark& mark : kMarks) {
    if (text.starts_with(mark.bytes)) {
      std::string hex;
      for (const char c : mark.bytes) {
        static constexpr char kDigits[] = "0123456789ABCDEF";
        const auto byte = static_cast<unsigned char>(c);
        hex += hex.empty() ? "" : " ";
        hex += kDigits[byte >> 4];
        hex += kDigits[byte & 15];
      }
      throw InputError(std::string(mark.encoding) + " text (byte-order mark " + hex +
                           "); depthcue reads UTF-8: save the file as UTF-8",
                       where);
    }
  }
  const std::size_t nul = text.find('\0');
  if (nul == std::string_view::npos) {
    return;
  }
  const std::string_view before = text.substr(0, nul);
  const std::size_t lineStart = before.rfind('\n');
  SourceLocation at = where;
  at.line =
      std::max(where.line, 1) + static_cast<int>(std::count(before.begin(), before.end(), '\n'));
  at.column = 1 + static_cast<int>(lineStart == std::string_view::npos ? nul : nul - lineStart - 1);
  throw InputError("NUL byte: not a text file, or a damaged one", at);
}

// The whole of the text file `path`, checked by checkTextEncoding; errors at `where`.
inline std::string readTextInput(const std::filesystem::path& path, const SourceLocation& where) {
  std::string text = readRegularFile(path, where);
  checkTextEncoding(text, where);
  return text;
}

} // namespace depthcue
