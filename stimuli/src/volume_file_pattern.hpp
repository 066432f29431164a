#pragma once

// Private to the volume loaders: the names of a volume's data files when a header spreads the
// volume over many (NRRD's and MetaImage's printf-style patterns), and how the values divide
// among them.

#include "depthcue/core/error.hpp"
#include "volume_data_reader.hpp"
#include "volume_header.hpp"

#include <cstdint>
#include <filesystem>
#include <glm/vec3.hpp>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace depthcue::stimuli::volume_io {

// The most data files one volume may name (a LIST or a pattern). Each file is opened and read
// on its own; real image stacks have hundreds to a few thousand slices, and 65536 keeps the
// names and pieces to a few MB where a 96-byte header naming 16 M files once held 1.2 GB.
inline constexpr std::uint64_t kMaxDataFiles = std::uint64_t{1} << 16;

// The largest magnitude of a pattern's min, max and step: a billion names any real slice
// number and keeps index arithmetic far from int64's limits.
inline constexpr std::int64_t kMaxPatternIndex = 1'000'000'000;

// The number of files indices min, min+step, ... up to max (inclusive) name. Throws
// InputError at `where` for an index beyond kMaxPatternIndex or indices that name no file.
std::uint64_t patternFileCount(std::int64_t min, std::int64_t max, std::int64_t step,
                               const SourceLocation& where);

// Expands a printf-style pattern holding exactly one integer conversion (%d, %03d, %i, %u,
// %5d; %% for a literal percent) for each index min, min+step, ... up to max (inclusive).
// Throws InputError at `where` for a malformed pattern, indices patternFileCount refuses, or
// more than kMaxDataFiles names.
std::vector<std::string> expandFilePattern(std::string_view pattern, std::int64_t min,
                                           std::int64_t max, std::int64_t step,
                                           const SourceLocation& where);

// Values per file when each file holds the `subdim` fastest axes, and the file count needed.
std::uint64_t valuesPerFile(const glm::u32vec3& dims, int subdim);
std::uint64_t filesNeeded(const glm::u32vec3& dims, int subdim);

// A file name and the header line that names it.
using NamedFile = std::pair<std::string, int>;

// Adds a LIST's name from header line `line` to `listed`; throws InputError at that line and
// `entry`'s field when the list would pass kMaxDataFiles, before the name is kept.
void addListed(std::vector<NamedFile>& listed, std::string name, int line, const HeaderMap& header,
               const HeaderEntry& entry);

// How a format spells its data-file entry (NRRD's "data file", MetaImage's ElementDataFile).
struct DataFileForms {
  std::string_view listForm;  // the LIST form, as an error shows it: "LIST [subdim]"
  std::string_view sizesKey;  // the sizes' key, for the file count's error: "sizes", "DimSize"
  std::string_view sizesNeed; // its verb: "need" (sizes) or "needs" (DimSize)
  // The error for a word that does not say how many of the fastest axes each file holds (1
  // to 3), with {} for the word: "subdimension {} is not between 1 and 3".
  std::string_view subdimError;
  bool subdimSuffixD = false; // MetaImage writes "2D" as well as "2"
};

// The pieces a data-file entry names, in order: "LIST [subdim]" (the `listed` names on the
// lines after the header, at most kMaxDataFiles), "pattern min max step [subdim]"
// (expandFilePattern), or a single
// file. Lists and patterns hold 2 axes a file unless they say otherwise; the count of files
// must fit `dims`. Each piece is a copy of `like` with its file (relative names resolved
// beside `headerPath`), place ("head.nhdr:9: data file 'head.17'") and share of the values.
std::vector<DataPiece> namedPieces(const HeaderMap& header, const HeaderEntry& entry,
                                   const std::vector<NamedFile>& listed, const DataFileForms& forms,
                                   const glm::u32vec3& dims, const DataPiece& like,
                                   const std::filesystem::path& headerPath);

// The piece attached to the header's own file, its data starting at `headerEnd`.
DataPiece attachedPiece(const std::filesystem::path& headerPath, std::uint64_t headerEnd,
                        std::uint64_t values, const DataPiece& like);

// A copy of `like` for `file` (a relative name lies beside `headerPath`) at `place`.
DataPiece pieceBeside(const std::filesystem::path& headerPath, std::filesystem::path file,
                      SourceLocation place, std::uint64_t values, const DataPiece& like);

} // namespace depthcue::stimuli::volume_io
