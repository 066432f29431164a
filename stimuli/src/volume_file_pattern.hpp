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

// Expands a printf-style pattern holding exactly one integer conversion (%d, %03d, %i, %u,
// %5d; %% for a literal percent) for each index min, min+step, ... up to max (inclusive).
// Throws InputError at `where` for a malformed pattern or indices that name no file.
std::vector<std::string> expandFilePattern(std::string_view pattern, std::int64_t min,
                                           std::int64_t max, std::int64_t step,
                                           const SourceLocation& where);

// Values per file when each file holds the `subdim` fastest axes, and the file count needed.
std::uint64_t valuesPerFile(const glm::u32vec3& dims, int subdim);
std::uint64_t filesNeeded(const glm::u32vec3& dims, int subdim);

// A file name and the header line that names it.
using NamedFile = std::pair<std::string, int>;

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
// lines after the header), "pattern min max step [subdim]" (expandFilePattern), or a single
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
