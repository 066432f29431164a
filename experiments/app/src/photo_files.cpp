#include "photo_files.hpp"

#include "depthcue/app/front_ends.hpp"
#include "depthcue/core/error.hpp"
#include "depthcue/core/quoted_text.hpp"
#include "depthcue/renderer/image.hpp"
#include "depthcue/results/session_writer.hpp"
#include "depthcue/results/trial_record.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <fmt/format.h>
#include <fstream>
#include <iterator>

namespace depthcue::app {

namespace fs = std::filesystem;

namespace {

std::string lowered(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

bool isPhotoExtension(const std::string& extension) {
  const std::string e = lowered(extension);
  return e == ".png" || e == ".jpg" || e == ".jpeg" || e == ".tif" || e == ".tiff";
}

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
    if (at + 2 > size_) {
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
    const auto denominator = u32(*valueAt + 4);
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

std::optional<double> parseFocusDistanceMm(std::string_view text) {
  std::string t(text);
  t.erase(std::remove_if(t.begin(), t.end(), [](unsigned char c) { return std::isspace(c); }),
          t.end());
  t = lowered(t);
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

std::optional<double> exifSubjectDistanceMm(const fs::path& path) {
  const std::string extension = lowered(path.extension().string());
  if (extension == ".tif" || extension == ".tiff") {
    // A TIFF's IFDs may lie anywhere in it; photos are read whole anyway.
    const std::vector<std::uint8_t> bytes = fileBytes(path, std::size_t{1} << 28);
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

SessionPhotos sessionPhotos(const std::string& session, const fs::path& dir) {
  const results::SessionFileContents contents = results::readSessionFile(session);
  results::requireColumns(session, contents.header,
                          {"trial", "experiment", "response", "protocol_sha256"});
  const std::vector<results::TrialRecord> records = results::recordsOf(session, contents);
  if (records.empty()) {
    throw InputError(fmt::format("{}: has no rows", session));
  }
  if (!fs::is_directory(dir)) {
    throw IoError(fmt::format("{}: not a folder of photos", dir.string()));
  }
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_regular_file() && isPhotoExtension(entry.path().extension().string())) {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  SessionPhotos out;
  out.protocolSha256 = records.front().protocolSha256;
  for (std::size_t r = 0; r < records.size(); ++r) {
    const results::TrialRecord& record = records[r];
    const int line = static_cast<int>(r + 2);
    if (record.experiment != "focus-squares") {
      throw InputError(fmt::format("{}; a focus stack is a focus-squares session",
                                   quotedText(record.experiment)),
                       SourceLocation{session, line, 0, "column 'experiment'"});
    }
    const std::string prefix = fmt::format("trial_{:03d}", record.trial);
    std::vector<fs::path> matches;
    for (const auto& f : files) {
      const std::string stem = f.stem().string();
      if (stem == prefix || stem.starts_with(prefix + "_")) {
        matches.push_back(f);
      }
    }
    if (matches.size() != 1) {
      throw InputError(fmt::format("trial {}: {} photos in {} named {}* (.png, .jpg, .jpeg, .tif, "
                                   ".tiff); need exactly one",
                                   record.trial, matches.size(), dir.string(), prefix),
                       SourceLocation{session, line, 0, "column 'trial'"});
    }
    SessionPhoto photo;
    photo.path = matches.front();
    if (const auto exif = exifSubjectDistanceMm(photo.path)) {
      photo.focusMm = *exif;
      photo.focusSource = "exif";
    } else {
      std::string text = record.response;
      std::string column = "response";
      if (text.empty()) {
        for (const auto& [factor, level] : record.conditions) {
          if (factor == "focusSetting") {
            text = level;
            column = "focusSetting";
          }
        }
      }
      const auto mm = parseFocusDistanceMm(text);
      if (!mm) {
        throw InputError(fmt::format("{} is not a focus distance (a number in mm, or with mm, cm "
                                     "or m), and {} has no EXIF SubjectDistance",
                                     quotedText(text), photo.path.filename().string()),
                         SourceLocation{session, line, 0, fmt::format("column '{}'", column)});
      }
      photo.focusMm = *mm;
      photo.focusSource = "session";
    }
    out.photos.push_back(std::move(photo));
  }
  return out;
}

analysis::GreyImage readPhotoGrey(const fs::path& path) {
  const std::string extension = lowered(path.extension().string());
  if (extension != ".png") {
    if (frontEnds().readPhoto == nullptr) {
      throw InputError(
          fmt::format("{}: {}", path.string(), builtWithoutGui("reading JPEG and TIFF photos")));
    }
    return frontEnds().readPhoto(path);
  }
  const renderer::Image8 image = renderer::readPng(path);
  analysis::GreyImage grey{image.width, image.height, {}};
  grey.pixels.resize(static_cast<std::size_t>(image.width) * image.height);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      double v = 0.0;
      if (image.channels >= 3) {
        v = 0.2126 * image.at(x, y, 0) + 0.7152 * image.at(x, y, 1) + 0.0722 * image.at(x, y, 2);
      } else {
        v = image.at(x, y, 0);
      }
      grey.pixels[static_cast<std::size_t>(y) * image.width + x] = static_cast<float>(v / 255.0);
    }
  }
  return grey;
}

} // namespace depthcue::app
