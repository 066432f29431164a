#include "volume_header.hpp"

#include "depthcue/core/input_file.hpp"
#include "depthcue/core/parse_number.hpp"
#include "depthcue/core/text.hpp"
#include "depthcue/stimuli/volume_loader.hpp"

#include <cerrno>
#include <cstring>
#include <fmt/format.h>
#include <limits>

namespace depthcue::stimuli::volume_io {

HeaderLines::HeaderLines(const std::filesystem::path& path) : file_(path.string()) {
  RegularFile file(path, SourceLocation{file_, 0, 0, ""});
  in_ = file.releaseToStdio();
  if (in_ == nullptr) {
    throw IoError(fmt::format("cannot open: {}", std::strerror(errno)),
                  SourceLocation{file_, 0, 0, ""});
  }
}

HeaderLines::~HeaderLines() {
  std::fclose(in_);
}

bool HeaderLines::next(std::string& line) {
  line.clear();
  int c = 0;
  while ((c = std::getc(in_)) != EOF && c != '\n') {
    if (line.size() == kMaxHeaderLineBytes) {
      throw InputError(fmt::format("header line is longer than {} bytes", kMaxHeaderLineBytes),
                       SourceLocation{file_, line_ + 1, 0, ""});
    }
    line += static_cast<char>(c);
  }
  if (std::ferror(in_)) {
    throw IoError(fmt::format("cannot read: {}", std::strerror(errno)),
                  SourceLocation{file_, line_ + 1, 0, ""});
  }
  if (c == EOF && line.empty()) {
    return false;
  }
  ++line_;
  // A header is text: UTF-16 or a NUL byte would otherwise surface as a puzzling field error.
  checkTextEncoding(line, SourceLocation{file_, line_, 0, ""});
  offset_ += line.size() + (c == '\n' ? 1 : 0);
  if (!line.empty() && line.back() == '\r') {
    line.pop_back();
  }
  return true;
}

std::string shown(std::string_view s) {
  constexpr std::size_t kMax = 60;
  std::string out;
  for (const char c : s.substr(0, kMax)) {
    out += c >= 0x20 && c < 0x7f ? c : '?';
  }
  return "'" + out + (s.size() > kMax ? "...'" : "'");
}

void HeaderMap::add(std::string key, std::string value, int line) {
  if (entries_.size() == kMaxHeaderEntries) {
    throw InputError(fmt::format("more than {} header entries", kMaxHeaderEntries),
                     SourceLocation{file_, line, 0, ""});
  }
  std::string normal = normalise_(key);
  const auto found = entries_.find(normal);
  if (found != entries_.end()) {
    // "file:line: field 'type' given twice": the key is the subject, not a place.
    throw InputError(
        fmt::format("{}'{}' given twice (first on line {})", noun_, key, found->second.line),
        SourceLocation{file_, line, 0, ""});
  }
  entries_.emplace(std::move(normal), HeaderEntry{std::move(key), std::move(value), line});
}

const HeaderEntry* HeaderMap::find(std::string_view key) const {
  const auto found = entries_.find(normalise_(key));
  return found == entries_.end() ? nullptr : &found->second;
}

const HeaderEntry& HeaderMap::require(std::string_view key) const {
  const HeaderEntry* entry = find(key);
  if (entry == nullptr) {
    throw InputError(fmt::format("required {}'{}' is missing", noun_, key), place());
  }
  return *entry;
}

SourceLocation HeaderMap::where(const HeaderEntry& entry) const {
  return SourceLocation{file_, entry.line, 0, fmt::format("{}'{}'", noun_, entry.key)};
}

InputError HeaderMap::error(const HeaderEntry& entry, const std::string& message) const {
  return InputError(message, where(entry));
}

glm::u32vec3 parseDims(std::string_view value, const SourceLocation& where) {
  const auto words = splitWords(value);
  if (words.size() != 3) {
    throw InputError(fmt::format("expected 3 sizes, found {}", words.size()), where);
  }
  glm::u32vec3 dims{0, 0, 0};
  std::uint64_t count = 1;
  for (int i = 0; i < 3; ++i) {
    const auto v = parseInteger(words[static_cast<std::size_t>(i)]);
    if (!v || *v <= 0 || *v > std::numeric_limits<std::uint32_t>::max()) {
      throw InputError(fmt::format("size {} is not a positive integer below 2^32",
                                   shown(words[static_cast<std::size_t>(i)])),
                       where);
    }
    dims[i] = static_cast<std::uint32_t>(*v);
    // Compared by division: the product itself (up to 2^34 times 2^32) could pass 2^64 and
    // wrap to a small count, e.g. 131072 x 131072 x 1073741824 to 0.
    if (static_cast<std::uint64_t>(*v) > kMaxVolumeVoxels / count) {
      throw InputError(fmt::format("{} x {} x {} voxels is more than the {} a volume may have",
                                   words[0], words[1], words[2], kMaxVolumeVoxels),
                       where);
    }
    count *= static_cast<std::uint64_t>(*v);
  }
  return dims;
}

} // namespace depthcue::stimuli::volume_io
