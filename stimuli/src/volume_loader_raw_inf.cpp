// The study's RAW + .inf pair: unsigned bytes alone in the .raw, the three dimensions in the
// .inf beside it.

#include "depthcue/core/error.hpp"
#include "depthcue/core/input_file.hpp"
#include "depthcue/core/parse_number.hpp"
#include "depthcue/core/text.hpp"
#include "volume_data_reader.hpp"
#include "volume_header.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

namespace depthcue::stimuli {

using namespace volume_io;

LoadedVolume loadRawInf(const std::filesystem::path& rawPath) {
  std::filesystem::path infPath = rawPath;
  infPath.replace_extension(".inf");
  // A missing or unreadable .inf is named with the volume it belongs to; one that opens is
  // read as every input is (RegularFile: a FIFO or a device is refused at once, not read).
  const int probe = ::open(infPath.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (probe < 0) {
    throw InputError(fmt::format("{}: cannot open its dimensions file {}: {}", rawPath.string(),
                                 infPath.string(), std::strerror(errno)));
  }
  ::close(probe);
  const SourceLocation where{infPath.string(), 0, 0, ""};
  // Three whole numbers, as the study's hand-made files and writeRawInf hold them.
  constexpr std::uint64_t kMaxInfBytes = 4096;
  const RegularFile inf(infPath, where);
  const std::string text = inf.size() > kMaxInfBytes ? std::string() : inf.readAll(where);
  if (inf.size() > kMaxInfBytes || text.size() > kMaxInfBytes) {
    throw InputError("not a dimensions file: longer than 4096 bytes", where);
  }
  const auto words = splitWords(text);
  if (words.size() != 3) {
    throw InputError(
        fmt::format("expected three dimensions 'nx ny nz', found {} words", words.size()), where);
  }
  for (const std::string_view word : words) {
    const auto v = parseInteger(word);
    if (!v || *v <= 0) {
      const auto line =
          1 + std::count(text.cbegin(), text.cbegin() + (word.data() - text.data()), '\n');
      throw InputError(fmt::format("dimension {} is not a positive integer", shown(word)),
                       SourceLocation{where.file, static_cast<int>(line), 0, ""});
    }
  }
  DataLayout layout;
  layout.dims = parseDims(text, where);
  DataPiece piece;
  piece.file = rawPath;
  piece.place = SourceLocation{rawPath.string(), 0, 0, ""};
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

} // namespace depthcue::stimuli
