#include "volume_data_reader.hpp"

#include "depthcue/core/input_file.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fmt/format.h>
#include <limits>
#include <unistd.h>
#include <zlib.h>

namespace depthcue::stimuli::volume_io {

namespace {

struct FileTypeTraits {
  const char* name; // as messages and VolumeFileInfo::fileValueType show it
  std::size_t bytes;
};

// In FileType's order.
constexpr std::array<FileTypeTraits, 5> kFileTypes = {
    {{"int8", 1}, {"uint8", 1}, {"int16", 2}, {"uint16", 2}, {"float", 4}}};

const FileTypeTraits& traits(FileType type) {
  return kFileTypes.at(static_cast<std::size_t>(type));
}

} // namespace

std::size_t bytesPerValue(FileType type) {
  return traits(type).bytes;
}

const char* typeName(FileType type) {
  return traits(type).name;
}

namespace {

// deflate cannot compress better than about 1032:1; a stream claiming more is truncated.
constexpr std::uint64_t kMaxDeflateRatio = 1032;

std::string valuesNeed(const DataLayout& layout, const DataPiece& piece) {
  return fmt::format("{} {} values need {} bytes", piece.values, typeName(layout.type),
                     piece.values * bytesPerValue(layout.type));
}

// A piece's data file, read through the very descriptor RegularFile checked (a FIFO or a
// device refused without blocking on it), so no file swapped in after the check is read.
class DataFile {
public:
  explicit DataFile(const DataPiece& piece) {
    // A file the header names but that is not there is the header's fault: an input error.
    if (::access(piece.file.c_str(), F_OK) != 0 && errno == ENOENT) {
      throw InputError(fmt::format("cannot open: {}", std::strerror(ENOENT)), piece.place);
    }
    RegularFile file(piece.file, piece.place);
    size_ = file.size();
    in_ = file.releaseToStdio();
    if (in_ == nullptr) {
      throw IoError(fmt::format("cannot open: {}", std::strerror(errno)), piece.place);
    }
  }
  ~DataFile() { std::fclose(in_); }
  DataFile(const DataFile&) = delete;
  DataFile& operator=(const DataFile&) = delete;

  // The size when opened.
  std::uint64_t size() const { return size_; }
  bool seek(std::uint64_t offset) {
    return ::fseeko(in_, static_cast<off_t>(offset), SEEK_SET) == 0;
  }
  std::uint64_t tell() const { return static_cast<std::uint64_t>(::ftello(in_)); }
  // Reads past the next line break; false where the file ends before one.
  bool skipLine() {
    for (int c = std::getc(in_); c != EOF; c = std::getc(in_)) {
      if (c == '\n') {
        return true;
      }
    }
    return false;
  }
  // Reads up to `count` bytes into `out`; returns how many it read.
  std::uint64_t read(std::uint8_t* out, std::uint64_t count) {
    return std::fread(out, 1, static_cast<std::size_t>(count), in_);
  }

private:
  std::FILE* in_ = nullptr;
  std::uint64_t size_ = 0;
};

// Skips `piece.lineSkip` lines from startOffset; returns where the data region then begins.
std::uint64_t skipLines(DataFile& in, const DataPiece& piece) {
  if (piece.startOffset > in.size()) {
    throw InputError("data truncated: the file ends inside the header", piece.place);
  }
  if (!in.seek(piece.startOffset)) {
    throw IoError(fmt::format("cannot read: {}", std::strerror(errno)), piece.place);
  }
  for (std::uint64_t i = 0; i < piece.lineSkip; ++i) {
    if (!in.skipLine()) { // no newline ends the line, so no data can follow it
      throw InputError(
          fmt::format("data truncated: the file ends before the {} lines to skip", piece.lineSkip),
          piece.place);
    }
  }
  return in.tell();
}

// Where a raw piece's values start, checked to lie wholly inside the file.
std::uint64_t rawDataOffset(DataFile& in, const DataLayout& layout, const DataPiece& piece) {
  const std::uint64_t fileSize = in.size();
  const std::uint64_t region = skipLines(in, piece);
  const std::uint64_t need = piece.values * bytesPerValue(layout.type);
  const std::uint64_t available = fileSize - region;
  if (piece.byteSkip == -1) {
    if (available < need) {
      throw InputError(fmt::format("data truncated: {} bytes of data where {}", available,
                                   valuesNeed(layout, piece)),
                       piece.place);
    }
    return fileSize - need;
  }
  const auto skip = static_cast<std::uint64_t>(piece.byteSkip);
  if (available < skip || available - skip < need) {
    throw InputError(fmt::format("data truncated: {} bytes of data{} where {}",
                                 available < skip ? 0 : available - skip,
                                 skip > 0 ? fmt::format(" after skipping {}", skip) : std::string(),
                                 valuesNeed(layout, piece)),
                     piece.place);
  }
  return region + skip;
}

void readRaw(DataFile& in, std::uint64_t offset, std::uint8_t* out, std::uint64_t count,
             const DataPiece& piece) {
  const std::uint64_t got = in.seek(offset) ? in.read(out, count) : 0;
  if (got != count) {
    throw InputError(fmt::format("read error after {} of {} bytes", got, count), piece.place);
  }
}

// Inflates one piece, discarding byteSkip bytes and appending its values' bytes to `out`.
void inflatePiece(DataFile& in, const DataLayout& layout, const DataPiece& piece,
                  std::vector<std::uint8_t>& out) {
  const std::uint64_t region = skipLines(in, piece);
  const std::uint64_t compressedSize = in.size() - region;
  const std::uint64_t skip = static_cast<std::uint64_t>(piece.byteSkip);
  const std::uint64_t need = piece.values * bytesPerValue(layout.type);
  const std::uint64_t wanted = skip + need;
  if (compressedSize == 0 || wanted / kMaxDeflateRatio > compressedSize) {
    throw InputError(fmt::format("compressed data truncated: {} bytes cannot hold what {}",
                                 compressedSize, valuesNeed(layout, piece)),
                     piece.place);
  }
  std::vector<std::uint8_t> compressed(compressedSize);
  readRaw(in, region, compressed.data(), compressedSize, piece);

  z_stream z{};
  if (inflateInit2(&z, 15 + 32) != Z_OK) { // 15 + 32: accept gzip or zlib headers
    throw InputError("cannot start decompression", piece.place);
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
    return InputError(
        fmt::format("compressed data corrupt: {}", z.msg != nullptr ? z.msg : zError(status)),
        piece.place);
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
        fmt::format("compressed data truncated: they decompress to {} bytes{} where {}",
                    produced < skip ? 0 : produced - skip,
                    skip > 0 ? fmt::format(" after skipping {}", skip) : std::string(),
                    valuesNeed(layout, piece)),
        piece.place);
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
      throw InputError("compressed data truncated: the stream ends before its end marker",
                       piece.place);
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
      DataFile in(piece);
      offsets.push_back(rawDataOffset(in, layout, piece));
    }
    bytes.resize(total * bpv);
    std::uint64_t at = 0;
    for (std::size_t i = 0; i < layout.pieces.size(); ++i) {
      const DataPiece& piece = layout.pieces[i];
      DataFile in(piece);
      readRaw(in, offsets[i], bytes.data() + at, piece.values * bpv, piece);
      at += piece.values * bpv;
    }
  } else {
    for (const DataPiece& piece : layout.pieces) {
      DataFile in(piece);
      inflatePiece(in, layout, piece, bytes);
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

} // namespace depthcue::stimuli::volume_io
