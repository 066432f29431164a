#include "focus_distance.hpp"

#include "depthcue/app/args.hpp"
#include "depthcue/core/text.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace depthcue::app {

namespace fs = std::filesystem;

namespace {

// --- EXIF ------------------------------------------------------------------------------------
// Only what finding SubjectDistance needs: the TIFF header, IFD0, its pointer to the Exif IFD
// (tag 0x8769) and that IFD's entry 0x9206 (one RATIONAL). Every read is bounds-checked, so a
// damaged block yields "no distance", never a read outside the file.

class TiffBlock {
public:
  TiffBlock(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {
    if (size_ >= 8 && data_[0] == 'I' && data_[1] == 'I') {
      little_ = true;
      valid_ = true;
    } else if (size_ >= 8 && data_[0] == 'M' && data_[1] == 'M') {
      little_ = false;
      valid_ = true;
    }
    valid_ = valid_ && u16(2).value_or(0) == 42;
  }

  std::optional<std::uint16_t> u16(std::size_t at) const {
    if (at > size_ || size_ - at < 2) { // no wrap-around whatever the offset
      return std::nullopt;
    }
    return little_ ? static_cast<std::uint16_t>(data_[at] | (data_[at + 1] << 8))
                   : static_cast<std::uint16_t>((data_[at] << 8) | data_[at + 1]);
  }
  std::optional<std::uint32_t> u32(std::size_t at) const {
    const auto a = u16(at);
    const auto b = u16(at + 2);
    if (!a || !b) {
      return std::nullopt;
    }
    return little_ ? (std::uint32_t{*b} << 16) | *a : (std::uint32_t{*a} << 16) | *b;
  }

  // The 12-byte entry of `tag` in the IFD at `ifd`, as the offset of the entry.
  std::optional<std::size_t> entry(std::size_t ifd, std::uint16_t tag) const {
    const auto count = u16(ifd);
    if (!count) {
      return std::nullopt;
    }
    for (std::size_t i = 0; i < *count; ++i) {
      const std::size_t at = ifd + 2 + 12 * i;
      const auto t = u16(at);
      if (!t) {
        return std::nullopt;
      }
      if (*t == tag) {
        return at;
      }
    }
    return std::nullopt;
  }

  std::optional<double> subjectDistanceM() const {
    if (!valid_) {
      return std::nullopt;
    }
    const auto ifd0 = u32(4);
    if (!ifd0) {
      return std::nullopt;
    }
    const auto pointer = entry(*ifd0, 0x8769);
    if (!pointer) {
      return std::nullopt;
    }
    const auto exifIfd = u32(*pointer + 8);
    if (!exifIfd) {
      return std::nullopt;
    }
    const auto distance = entry(*exifIfd, 0x9206);
    if (!distance || u16(*distance + 2).value_or(0) != 5) { // 5: RATIONAL
      return std::nullopt;
    }
    const auto valueAt = u32(*distance + 8);
    if (!valueAt) {
      return std::nullopt;
    }
    const auto numerator = u32(*valueAt);
    const auto denominator = u32(std::size_t{*valueAt} + 4);
    // 0/x: unknown; 0xFFFFFFFF/x: infinity (EXIF 2.3, SubjectDistance).
    if (!numerator || !denominator || *denominator == 0 || *numerator == 0 ||
        *numerator == 0xFFFFFFFFu) {
      return std::nullopt;
    }
    return static_cast<double>(*numerator) / static_cast<double>(*denominator);
  }

private:
  const std::uint8_t* data_;
  std::size_t size_;
  bool little_ = true;
  bool valid_ = false;
};

std::vector<std::uint8_t> fileBytes(const fs::path& path, std::size_t limit) {
  std::ifstream in(path, std::ios::binary);
  std::vector<std::uint8_t> bytes;
  bytes.resize(limit);
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(limit));
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  return bytes;
}

} // namespace

std::optional<double> exifSubjectDistanceMm(const fs::path& path) {
  const std::string extension = asciiLowercase(path.extension().string());
  if (extension == ".tif" || extension == ".tiff") {
    // A TIFF's IFDs may lie anywhere in it: read it whole (up to 256 MiB), sized by the file.
    std::error_code ec;
    const auto size = fs::file_size(path, ec);
    if (ec) {
      return std::nullopt;
    }
    const std::vector<std::uint8_t> bytes =
        fileBytes(path, std::min<std::uintmax_t>(size, std::uintmax_t{1} << 28));
    const auto metres = TiffBlock(bytes.data(), bytes.size()).subjectDistanceM();
    return metres ? std::optional<double>(*metres * 1000.0) : std::nullopt;
  }
  if (extension != ".jpg" && extension != ".jpeg") {
    return std::nullopt;
  }
  // The APP1 segment comes before the image data; 256 KiB holds every marker before it.
  const std::vector<std::uint8_t> bytes = fileBytes(path, std::size_t{1} << 18);
  if (bytes.size() < 4 || bytes[0] != 0xFF || bytes[1] != 0xD8) {
    return std::nullopt;
  }
  std::size_t at = 2;
  while (at + 4 <= bytes.size() && bytes[at] == 0xFF) {
    if (bytes[at + 1] == 0xFF) { // fill bytes may pad a marker (JPEG B.1.1.2)
      ++at;
      continue;
    }
    const std::uint8_t marker = bytes[at + 1];
    const std::size_t length = (std::size_t{bytes[at + 2]} << 8) | bytes[at + 3];
    if (marker == 0xDA || length < 2) { // start of scan: no EXIF after it
      return std::nullopt;
    }
    const std::size_t body = at + 4;
    const std::size_t bodySize = length - 2;
    if (marker == 0xE1 && bodySize >= 6 && body + bodySize <= bytes.size() &&
        std::equal(bytes.begin() + static_cast<std::ptrdiff_t>(body),
                   bytes.begin() + static_cast<std::ptrdiff_t>(body + 6), "Exif\0\0")) {
      const auto metres = TiffBlock(bytes.data() + body + 6, bodySize - 6).subjectDistanceM();
      return metres ? std::optional<double>(*metres * 1000.0) : std::nullopt;
    }
    at = body + bodySize;
  }
  return std::nullopt;
}

std::optional<double> parseFocusDistanceMm(std::string_view text) {
  std::string t(text);
  t.erase(std::remove_if(t.begin(), t.end(), [](unsigned char c) { return std::isspace(c); }),
          t.end());
  t = asciiLowercase(t);
  double scale = 1.0;
  const auto strip = [&](std::string_view suffix, double factor) {
    if (t.size() > suffix.size() && t.ends_with(suffix)) {
      t.resize(t.size() - suffix.size());
      scale = factor;
      return true;
    }
    return false;
  };
  (void)(strip("mm", 1.0) || strip("cm", 10.0) || strip("m", 1000.0));
  const auto value = Args::parseDouble(t);
  if (!value || !(*value > 0.0) || !std::isfinite(*value * scale)) {
    return std::nullopt;
  }
  return *value * scale;
}

} // namespace depthcue::app
