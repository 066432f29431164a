#include "depthcue/stimuli/volume_loader.hpp"

#include "depthcue/core/error.hpp"
#include "volume_loader_common.hpp"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fmt/format.h>
#include <limits>
#include <zlib.h>

namespace depthcue::stimuli {

namespace volume_io {

std::size_t bytesPerValue(FileType type) {
  switch (type) {
  case FileType::Int8:
  case FileType::UInt8:
    return 1;
  case FileType::Int16:
  case FileType::UInt16:
    return 2;
  case FileType::Float32:
    return 4;
  }
  return 1;
}

const char* typeName(FileType type) {
  switch (type) {
  case FileType::Int8:
    return "int8";
  case FileType::UInt8:
    return "uint8";
  case FileType::Int16:
    return "int16";
  case FileType::UInt16:
    return "uint16";
  case FileType::Float32:
    return "float";
  }
  return "uint8";
}

bool HeaderLines::next(std::string& line) {
  if (!std::getline(in_, line)) {
    return false;
  }
  ++line_;
  offset_ += line.size() + (in_.eof() ? 0 : 1);
  if (!line.empty() && line.back() == '\r') {
    line.pop_back();
  }
  return true;
}

std::ifstream openHeader(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw IoError(fmt::format("{}: cannot open: {}", path.string(), std::strerror(errno)));
  }
  return in;
}

std::string_view trim(std::string_view s) {
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!s.empty() && space(s.front())) {
    s.remove_prefix(1);
  }
  while (!s.empty() && space(s.back())) {
    s.remove_suffix(1);
  }
  return s;
}

std::vector<std::string_view> splitWords(std::string_view s) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i])) != 0) {
      ++i;
    }
    const std::size_t start = i;
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i])) == 0) {
      ++i;
    }
    if (i > start) {
      words.push_back(s.substr(start, i - start));
    }
  }
  return words;
}

std::string lowercase(std::string_view s) {
  std::string out(s);
  for (char& c : out) {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

std::string shown(std::string_view s) {
  constexpr std::size_t kMax = 60;
  std::string out;
  for (const char c : s.substr(0, kMax)) {
    out += std::isprint(static_cast<unsigned char>(c)) != 0 ? c : '?';
  }
  return "'" + out + (s.size() > kMax ? "...'" : "'");
}

std::optional<std::int64_t> parseInt(std::string_view s) {
  std::int64_t v = 0;
  if (!s.empty() && s.front() == '+') {
    s.remove_prefix(1);
  }
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) {
    return std::nullopt;
  }
  return v;
}

std::optional<double> parseDouble(std::string_view s) {
  double v = 0.0;
  if (!s.empty() && s.front() == '+') {
    s.remove_prefix(1);
  }
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) {
    return std::nullopt;
  }
  return v;
}

glm::u32vec3 parseDims(std::string_view value, const std::string& where) {
  const auto words = splitWords(value);
  if (words.size() != 3) {
    throw InputError(fmt::format("{}: expected 3 sizes, found {}", where, words.size()));
  }
  glm::u32vec3 dims{0, 0, 0};
  std::uint64_t count = 1;
  for (int i = 0; i < 3; ++i) {
    const auto v = parseInt(words[static_cast<std::size_t>(i)]);
    if (!v || *v <= 0 || *v > std::numeric_limits<std::uint32_t>::max()) {
      throw InputError(fmt::format("{}: size {} is not a positive integer below 2^32", where,
                                   shown(words[static_cast<std::size_t>(i)])));
    }
    dims[i] = static_cast<std::uint32_t>(*v);
    // Both factors are below 2^34 and 2^32 here, so this product cannot overflow 64 bits.
    count *= static_cast<std::uint64_t>(*v);
    if (count > kMaxVolumeVoxels) {
      throw InputError(fmt::format("{}: {} x {} x {} voxels is more than the {} a volume may have",
                                   where, words[0], words[1], words[2], kMaxVolumeVoxels));
    }
  }
  return dims;
}

namespace {

// One printf integer conversion: where it sits and how it pads.
struct Conversion {
  std::string prefix;
  std::string suffix;
  bool zeroPad = false;
  bool leftAlign = false;
  int width = 0;
};

// Copies literal text up to the next conversion, turning "%%" into "%"; returns the index of
// the '%' that starts a conversion, or npos.
std::size_t copyLiteral(std::string_view pattern, std::size_t from, std::string& out) {
  std::size_t i = from;
  while (i < pattern.size()) {
    if (pattern[i] == '%') {
      if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
        out += '%';
        i += 2;
        continue;
      }
      return i;
    }
    out += pattern[i++];
  }
  return std::string_view::npos;
}

Conversion parseConversion(std::string_view pattern, const std::string& where) {
  const auto bad = [&]() {
    return InputError(fmt::format("{}: file name pattern {} must hold exactly one integer "
                                  "conversion such as %d or %03d",
                                  where, shown(pattern)));
  };
  Conversion c;
  std::size_t i = copyLiteral(pattern, 0, c.prefix);
  if (i == std::string_view::npos) {
    throw bad();
  }
  ++i;
  while (i < pattern.size() && (pattern[i] == '0' || pattern[i] == '-')) {
    (pattern[i] == '0' ? c.zeroPad : c.leftAlign) = true;
    ++i;
  }
  while (i < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[i])) != 0) {
    c.width = c.width * 10 + (pattern[i] - '0');
    if (c.width > 64) {
      throw bad();
    }
    ++i;
  }
  if (i >= pattern.size() || (pattern[i] != 'd' && pattern[i] != 'i' && pattern[i] != 'u')) {
    throw bad();
  }
  if (copyLiteral(pattern, i + 1, c.suffix) != std::string_view::npos) {
    throw bad(); // a second conversion
  }
  return c;
}

std::string applyConversion(const Conversion& c, std::int64_t index) {
  std::string digits = fmt::format("{}", index < 0 ? -index : index);
  const std::string sign = index < 0 ? "-" : "";
  const std::size_t width = static_cast<std::size_t>(c.width);
  std::string number;
  if (c.leftAlign) {
    number = sign + digits;
    number.resize(std::max(width, number.size()), ' ');
  } else if (c.zeroPad && sign.size() + digits.size() < width) {
    number = sign + std::string(width - sign.size() - digits.size(), '0') + digits;
  } else {
    number = sign + digits;
    if (number.size() < width) {
      number.insert(0, width - number.size(), ' ');
    }
  }
  return c.prefix + number + c.suffix;
}

} // namespace

std::vector<std::string> expandFilePattern(std::string_view pattern, std::int64_t min,
                                           std::int64_t max, std::int64_t step,
                                           const std::string& where) {
  const Conversion conversion = parseConversion(pattern, where);
  if (step == 0 || (max - min) / step < 0 || (max != min && (max - min > 0) != (step > 0))) {
    throw InputError(
        fmt::format("{}: indices {} to {} in steps of {} name no file", where, min, max, step));
  }
  const std::int64_t count = (max - min) / step + 1;
  if (count > (std::int64_t{1} << 24)) {
    throw InputError(fmt::format("{}: indices {} to {} in steps of {} name {} files, too many",
                                 where, min, max, step, count));
  }
  std::vector<std::string> names;
  for (std::int64_t k = 0; k < count; ++k) {
    names.push_back(applyConversion(conversion, min + k * step));
  }
  return names;
}

std::uint64_t valuesPerFile(const glm::u32vec3& dims, int subdim) {
  std::uint64_t n = 1;
  for (int i = 0; i < subdim; ++i) {
    n *= dims[i];
  }
  return n;
}

std::uint64_t filesNeeded(const glm::u32vec3& dims, int subdim) {
  std::uint64_t n = 1;
  for (int i = subdim; i < 3; ++i) {
    n *= dims[i];
  }
  return n;
}

namespace {

// deflate cannot compress better than about 1032:1; a stream claiming more is truncated.
constexpr std::uint64_t kMaxDeflateRatio = 1032;

std::string valuesNeed(const DataLayout& layout, const DataPiece& piece) {
  return fmt::format("{} {} values need {} bytes", piece.values, typeName(layout.type),
                     piece.values * bytesPerValue(layout.type));
}

std::ifstream openPiece(const DataPiece& piece, std::uint64_t& fileSize) {
  std::error_code error;
  const bool isFile = std::filesystem::is_regular_file(piece.file, error);
  std::ifstream in;
  if (isFile) {
    in.open(piece.file, std::ios::binary);
  }
  if (!isFile || !in) {
    const int code = errno;
    throw InputError(fmt::format("{}: cannot open: {}", piece.label,
                                 isFile ? std::strerror(code) : "no such file"));
  }
  fileSize = std::filesystem::file_size(piece.file);
  return in;
}

// Skips `piece.lineSkip` lines from startOffset; returns where the data region then begins.
std::uint64_t skipLines(std::ifstream& in, const DataPiece& piece, std::uint64_t fileSize) {
  if (piece.startOffset > fileSize) {
    throw InputError(
        fmt::format("{}: data truncated: the file ends inside the header", piece.label));
  }
  in.seekg(static_cast<std::streamoff>(piece.startOffset));
  for (std::uint64_t i = 0; i < piece.lineSkip; ++i) {
    in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
    if (!in || in.eof()) { // eof: no newline ends the line, so no data can follow it
      throw InputError(fmt::format("{}: data truncated: the file ends before the {} lines to skip",
                                   piece.label, piece.lineSkip));
    }
  }
  return static_cast<std::uint64_t>(in.tellg());
}

// Where a raw piece's values start, checked to lie wholly inside the file.
std::uint64_t rawDataOffset(std::ifstream& in, const DataLayout& layout, const DataPiece& piece,
                            std::uint64_t fileSize) {
  const std::uint64_t region = skipLines(in, piece, fileSize);
  const std::uint64_t need = piece.values * bytesPerValue(layout.type);
  const std::uint64_t available = fileSize - region;
  if (piece.byteSkip == -1) {
    if (available < need) {
      throw InputError(fmt::format("{}: data truncated: {} bytes of data where {}", piece.label,
                                   available, valuesNeed(layout, piece)));
    }
    return fileSize - need;
  }
  const auto skip = static_cast<std::uint64_t>(piece.byteSkip);
  if (available < skip || available - skip < need) {
    throw InputError(fmt::format("{}: data truncated: {} bytes of data{} where {}", piece.label,
                                 available < skip ? 0 : available - skip,
                                 skip > 0 ? fmt::format(" after skipping {}", skip) : std::string(),
                                 valuesNeed(layout, piece)));
  }
  return region + skip;
}

void readRaw(std::ifstream& in, std::uint64_t offset, std::uint8_t* out, std::uint64_t count,
             const DataPiece& piece) {
  in.clear();
  in.seekg(static_cast<std::streamoff>(offset));
  in.read(reinterpret_cast<char*>(out), static_cast<std::streamsize>(count));
  if (static_cast<std::uint64_t>(in.gcount()) != count) {
    throw InputError(
        fmt::format("{}: read error after {} of {} bytes", piece.label, in.gcount(), count));
  }
}

// Inflates one piece, discarding byteSkip bytes and appending its values' bytes to `out`.
void inflatePiece(std::ifstream& in, const DataLayout& layout, const DataPiece& piece,
                  std::uint64_t fileSize, std::vector<std::uint8_t>& out) {
  const std::uint64_t region = skipLines(in, piece, fileSize);
  const std::uint64_t compressedSize = fileSize - region;
  const std::uint64_t skip = static_cast<std::uint64_t>(piece.byteSkip);
  const std::uint64_t need = piece.values * bytesPerValue(layout.type);
  const std::uint64_t wanted = skip + need;
  if (compressedSize == 0 || wanted / kMaxDeflateRatio > compressedSize) {
    throw InputError(fmt::format("{}: compressed data truncated: {} bytes cannot hold what {}",
                                 piece.label, compressedSize, valuesNeed(layout, piece)));
  }
  std::vector<std::uint8_t> compressed(compressedSize);
  readRaw(in, region, compressed.data(), compressedSize, piece);

  z_stream z{};
  if (inflateInit2(&z, 15 + 32) != Z_OK) { // 15 + 32: accept gzip or zlib headers
    throw InputError(fmt::format("{}: cannot start decompression", piece.label));
  }
  struct End {
    z_stream& z;
    ~End() { inflateEnd(&z); }
  } end{z};
  z.next_in = compressed.data();
  z.avail_in = 0;
  std::uint64_t fed = 0;
  std::uint64_t produced = 0; // bytes decompressed so far, skipped ones included
  const std::size_t base = out.size();
  std::vector<std::uint8_t> scratch(std::min<std::uint64_t>(skip, 1 << 20) + 1);
  constexpr std::uint64_t kChunk = std::uint64_t{4} << 20;
  const auto feed = [&]() {
    if (z.avail_in == 0 && fed < compressedSize) {
      const std::uint64_t n = std::min<std::uint64_t>(compressedSize - fed, 1u << 30);
      z.next_in = compressed.data() + fed;
      z.avail_in = static_cast<uInt>(n);
      fed += n;
    }
  };
  const auto inputUsedUp = [&]() { return z.avail_in == 0 && fed == compressedSize; };
  const auto corrupt = [&](int status) {
    return InputError(fmt::format("{}: compressed data corrupt: {}", piece.label,
                                  z.msg != nullptr ? z.msg : zError(status)));
  };
  int status = Z_OK;
  while (produced < wanted) {
    feed();
    std::uint64_t room = 0;
    if (produced < skip) {
      room = std::min<std::uint64_t>(skip - produced, scratch.size());
      z.next_out = scratch.data();
    } else {
      // Grow only as data actually arrive, so a lying header cannot make us allocate it all.
      const std::uint64_t done = produced - skip;
      room = std::min(kChunk, need - done);
      out.resize(base + done + room);
      z.next_out = out.data() + base + done;
    }
    z.avail_out = static_cast<uInt>(room);
    status = inflate(&z, Z_NO_FLUSH);
    produced += room - z.avail_out;
    if (produced >= skip) {
      out.resize(base + (produced - skip));
    }
    if (status == Z_STREAM_END) {
      if (produced < wanted && (inputUsedUp() || inflateReset(&z) != Z_OK)) {
        break; // else: concatenated gzip members
      }
    } else if (status == Z_BUF_ERROR && inputUsedUp()) {
      break; // input used up mid-stream
    } else if (status != Z_OK && status != Z_BUF_ERROR) {
      throw corrupt(status);
    }
  }
  if (produced < wanted) {
    throw InputError(
        fmt::format("{}: compressed data truncated: they decompress to {} bytes{} where {}",
                    piece.label, produced < skip ? 0 : produced - skip,
                    skip > 0 ? fmt::format(" after skipping {}", skip) : std::string(),
                    valuesNeed(layout, piece)));
  }
  // Read on to the stream's end, where zlib checks the trailer's checksum and length: a cut
  // or damaged stream is refused even when the values themselves came out whole. Up to 64 KiB
  // of surplus data are inflated for this; a longer surplus is accepted unchecked.
  std::uint8_t tail[4096];
  for (std::uint64_t surplus = 0; status != Z_STREAM_END && surplus < (1u << 16);) {
    feed();
    z.next_out = tail;
    z.avail_out = sizeof tail;
    status = inflate(&z, Z_NO_FLUSH);
    surplus += sizeof tail - z.avail_out;
    if (status == Z_BUF_ERROR && inputUsedUp()) {
      throw InputError(fmt::format("{}: compressed data truncated: the stream ends before its "
                                   "end marker",
                                   piece.label));
    }
    if (status != Z_OK && status != Z_BUF_ERROR && status != Z_STREAM_END) {
      throw corrupt(status);
    }
  }
}

template <typename T>
std::vector<T> assemble(const std::vector<std::uint8_t>& bytes, bool bigEndian, T flip) {
  std::vector<T> values(bytes.size() / sizeof(T));
  const std::uint8_t* p = bytes.data();
  for (T& v : values) {
    T bits = 0;
    for (std::size_t b = 0; b < sizeof(T); ++b) {
      const std::size_t shift = 8 * (bigEndian ? sizeof(T) - 1 - b : b);
      bits = static_cast<T>(bits | static_cast<T>(T{p[b]} << shift));
    }
    v = static_cast<T>(bits ^ flip);
    p += sizeof(T);
  }
  return values;
}

template <typename T>
void valueRange(const std::vector<T>& values, double offset, VolumeFileInfo& info) {
  bool any = false;
  T lo{};
  T hi{};
  for (const T v : values) {
    if constexpr (std::is_floating_point_v<T>) {
      if (std::isnan(v)) {
        continue;
      }
    }
    if (!any) {
      lo = hi = v;
      any = true;
    } else {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  info.minValue = any ? static_cast<double>(lo) + offset : std::nan("");
  info.maxValue = any ? static_cast<double>(hi) + offset : std::nan("");
}

} // namespace

LoadedVolume readVolume(const DataLayout& layout, std::string format) {
  const std::uint64_t bpv = bytesPerValue(layout.type);
  const std::uint64_t total = std::uint64_t{layout.dims.x} * layout.dims.y * layout.dims.z;
  std::vector<std::uint8_t> bytes;
  if (layout.compression == Compression::None) {
    // Every file's size first, so the volume is allocated only once all of them can fill it.
    std::vector<std::uint64_t> offsets;
    for (const DataPiece& piece : layout.pieces) {
      std::uint64_t fileSize = 0;
      std::ifstream in = openPiece(piece, fileSize);
      offsets.push_back(rawDataOffset(in, layout, piece, fileSize));
    }
    bytes.resize(total * bpv);
    std::uint64_t at = 0;
    for (std::size_t i = 0; i < layout.pieces.size(); ++i) {
      const DataPiece& piece = layout.pieces[i];
      std::uint64_t fileSize = 0;
      std::ifstream in = openPiece(piece, fileSize);
      readRaw(in, offsets[i], bytes.data() + at, piece.values * bpv, piece);
      at += piece.values * bpv;
    }
  } else {
    for (const DataPiece& piece : layout.pieces) {
      std::uint64_t fileSize = 0;
      std::ifstream in = openPiece(piece, fileSize);
      inflatePiece(in, layout, piece, fileSize, bytes);
    }
  }
  if (bytes.size() != total * bpv) {
    throw std::logic_error("volume pieces do not add up to the volume");
  }

  LoadedVolume loaded;
  loaded.volume.dims = layout.dims;
  loaded.volume.spacingMm = layout.spacingMm;
  loaded.info.format = std::move(format);
  loaded.info.fileValueType = typeName(layout.type);
  switch (layout.type) {
  case FileType::UInt8:
  case FileType::Int8: {
    const bool signedValues = layout.type == FileType::Int8;
    if (signedValues) {
      for (std::uint8_t& b : bytes) {
        b ^= 0x80u; // two's complement v → v + 128
      }
    }
    loaded.info.valueOffset = signedValues ? -128.0 : 0.0;
    valueRange(bytes, loaded.info.valueOffset, loaded.info);
    loaded.volume.voxels = std::move(bytes);
    break;
  }
  case FileType::UInt16:
  case FileType::Int16: {
    const bool signedValues = layout.type == FileType::Int16;
    // Flipping the sign bit of a two's complement int16 adds 32768 exactly.
    auto values = assemble<std::uint16_t>(bytes, layout.bigEndian, signedValues ? 0x8000u : 0u);
    loaded.info.valueOffset = signedValues ? -32768.0 : 0.0;
    valueRange(values, loaded.info.valueOffset, loaded.info);
    loaded.volume.voxels = std::move(values);
    break;
  }
  case FileType::Float32: {
    const auto bits = assemble<std::uint32_t>(bytes, layout.bigEndian, 0u);
    std::vector<float> values(bits.size());
    std::transform(bits.begin(), bits.end(), values.begin(),
                   [](std::uint32_t b) { return std::bit_cast<float>(b); });
    valueRange(values, 0.0, loaded.info);
    loaded.volume.voxels = std::move(values);
    break;
  }
  }
  return loaded;
}

} // namespace volume_io

using namespace volume_io;

LoadedVolume loadRawInf(const std::filesystem::path& rawPath) {
  std::filesystem::path infPath = rawPath;
  infPath.replace_extension(".inf");
  std::ifstream inf(infPath, std::ios::binary);
  if (!inf) {
    throw InputError(fmt::format("{}: cannot open its dimensions file {}: {}", rawPath.string(),
                                 infPath.string(), std::strerror(errno)));
  }
  // Three whole numbers, as the study's hand-made files and writeRawInf hold them.
  std::string text;
  text.resize(4096);
  inf.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(inf.gcount()));
  const std::string where = infPath.string();
  if (!inf.eof()) {
    throw InputError(fmt::format("{}: not a dimensions file: longer than 4096 bytes", where));
  }
  const auto words = splitWords(text);
  if (words.size() != 3) {
    throw InputError(fmt::format("{}: expected three dimensions 'nx ny nz', found {} words", where,
                                 words.size()));
  }
  for (const std::string_view word : words) {
    const auto v = parseInt(word);
    if (!v || *v <= 0) {
      const auto line =
          1 + std::count(text.cbegin(), text.cbegin() + (word.data() - text.data()), '\n');
      throw InputError(
          fmt::format("{}:{}: dimension {} is not a positive integer", where, line, shown(word)));
    }
  }
  DataLayout layout;
  layout.dims = parseDims(text, where);
  DataPiece piece;
  piece.file = rawPath;
  piece.label = rawPath.string();
  piece.values = std::uint64_t{layout.dims.x} * layout.dims.y * layout.dims.z;
  // The file has no header to say otherwise, so its size must match exactly: a longer file
  // means other dimensions or another voxel type than the .inf's unsigned bytes.
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(rawPath, error);
  if (!error && size > piece.values) {
    throw InputError(fmt::format("{}: holds {} bytes, but {}'s dimensions {} {} {} need {} "
                                 "(the format holds one unsigned byte per voxel)",
                                 rawPath.string(), size, infPath.filename().string(), layout.dims.x,
                                 layout.dims.y, layout.dims.z, piece.values));
  }
  layout.pieces.push_back(piece);
  LoadedVolume loaded = readVolume(layout, "raw+inf");
  loaded.info.spacingNote = "spacing not stored in RAW + .inf: 1 mm assumed on every axis";
  return loaded;
}

LoadedVolume loadVolumeFile(const std::filesystem::path& path) {
  const std::string ext = lowercase(path.extension().string());
  if (ext == ".nrrd" || ext == ".nhdr") {
    return loadNrrd(path);
  }
  if (ext == ".mhd" || ext == ".mha") {
    return loadMetaImage(path);
  }
  if (ext == ".raw") {
    return loadRawInf(path);
  }
  if (ext == ".inf") {
    std::filesystem::path raw = path;
    return loadRawInf(raw.replace_extension(".raw"));
  }
  throw InputError(fmt::format("{}: unknown volume format {} (expected .nrrd, .nhdr, .mhd, .mha, "
                               "or .raw with its .inf)",
                               path.string(), shown(ext.empty() ? "no extension" : ext)));
}

VolumeData loadVolume(const std::filesystem::path& path) {
  return loadVolumeFile(path).volume;
}

} // namespace depthcue::stimuli
