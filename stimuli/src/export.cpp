#include "depthcue/stimuli/export.hpp"

#include "depthcue/core/atomic_file.hpp"
#include "depthcue/core/error.hpp"
#include "depthcue/core/json_text.hpp"
#include "depthcue/stimuli/digest.hpp"
#include "export_format.hpp"

#include <bit>
#include <cstdio>
#include <fmt/format.h>

namespace depthcue::stimuli {

using namespace format;

namespace {

// Voxel bytes, little-endian whatever the host.
std::string voxelBytes(const VolumeData& volume) {
  std::string bytes;
  std::visit(
      [&bytes](const auto& voxels) {
        using T = typename std::decay_t<decltype(voxels)>::value_type;
        bytes.resize(voxels.size() * sizeof(T));
        std::size_t at = 0;
        for (const T v : voxels) {
          std::uint32_t bits = 0;
          if constexpr (std::is_same_v<T, float>) {
            bits = std::bit_cast<std::uint32_t>(v);
          } else {
            bits = v;
          }
          for (std::size_t i = 0; i < sizeof(T); ++i) {
            bytes[at++] = static_cast<char>((bits >> (8 * i)) & 0xFFu);
          }
        }
      },
      volume.voxels);
  return bytes;
}

} // namespace

std::string nrrdBytes(const VolumeData& volume) {
  std::string header = fmt::format("NRRD0004\n"
                                   "# depthcue stimulus volume\n"
                                   "type: {}\n"
                                   "dimension: 3\n"
                                   "sizes: {} {} {}\n"
                                   "spacings: {} {} {}\n"
                                   "units: \"mm\" \"mm\" \"mm\"\n"
                                   "encoding: raw\n",
                                   nrrdType(volume.type()), volume.dims.x, volume.dims.y,
                                   volume.dims.z, number(volume.spacingMm.x),
                                   number(volume.spacingMm.y), number(volume.spacingMm.z));
  if (volume.type() != VoxelType::UInt8) {
    header += "endian: little\n";
  }
  header += "\n";
  return header + voxelBytes(volume);
}

void writeNrrd(const std::filesystem::path& path, const VolumeData& volume) {
  writeFileAtomically(path, nrrdBytes(volume));
}

void writeRawInf(const std::filesystem::path& rawPath, const VolumeData& volume) {
  if (volume.type() != VoxelType::UInt8) {
    throw InputError(fmt::format("{}: the RAW + .inf format holds unsigned bytes only; write "
                                 "16-bit or float volumes as NRRD",
                                 rawPath.string()));
  }
  std::filesystem::path infPath = rawPath;
  infPath.replace_extension(".inf");
  const std::string rawTemp = atomicTemporaryName(rawPath);
  const std::string infTemp = atomicTemporaryName(infPath);
  writeTemporaryFile(rawTemp, rawPath, voxelBytes(volume));
  try {
    writeTemporaryFile(infTemp, infPath,
                       fmt::format("{} {} {}\n", volume.dims.x, volume.dims.y, volume.dims.z));
  } catch (...) {
    std::remove(rawTemp.c_str());
    throw;
  }
  try {
    renameIntoPlace(rawTemp, rawPath);
  } catch (...) {
    std::remove(infTemp.c_str());
    throw;
  }
  renameIntoPlace(infTemp, infPath); // last: the .inf marks the pair complete
}

std::string branchesJson(const BranchStructure& structure, const BranchParams& params,
                         std::uint64_t digest) {
  std::string out = "{\n";
  out += "  \"kind\": \"branches\",\n";
  out += fmt::format("  \"digest\": \"{}\",\n", digestHex(digest));
  out += fmt::format("  \"seed\": {},\n", params.seed);
  out += fmt::format("  \"parameters\": {{\"branches\": {}, \"minLines\": {}, \"maxLines\": {}, "
                     "\"minDistance\": {}, \"maxAttemptsPerVertex\": {}}},\n",
                     params.branches, params.minLines, params.maxLines, number(params.minDistance),
                     params.maxAttemptsPerVertex);
  out += fmt::format("  \"target\": {},\n", structure.targetBranch);
  out += fmt::format("  \"truthCorners\": {},\n", structure.truthCorners);
  out += fmt::format("  \"unplacedVertices\": {},\n", structure.unplacedVertices);
  out += jsonArray(
      "vertices", structure.vertices, [](const glm::dvec3& v) { return vec3Json(v); }, false);
  out += "  \"lines\": [";
  bool firstLine = true;
  for (std::size_t b = 0; b < structure.branches.size(); ++b) {
    const auto& vertices = structure.branches[b].vertices;
    for (std::size_t i = 1; i < vertices.size(); ++i) {
      out += fmt::format("{}\n    {{\"branch\": {}, \"from\": {}, \"to\": {}}}",
                         firstLine ? "" : ",", b, vertices[i - 1], vertices[i]);
      firstLine = false;
    }
  }
  out += firstLine ? "],\n" : "\n  ],\n";
  out += jsonArray(
      "branches", structure.branches,
      [](const Branch& branch) {
        return fmt::format("{{\"requestedLines\": {}, \"lines\": {}, \"vertices\": [{}]}}",
                           branch.requestedLines, branch.lines(), fmt::join(branch.vertices, ", "));
      },
      true);
  out += "}\n";
  return out;
}

namespace {

std::string rectangleJson(const Rectangle& r) {
  return fmt::format("{{\"centreMm\": [{}, {}, {}], \"widthMm\": {}, \"heightMm\": {}}}",
                     r.centreMm.x, r.centreMm.y, r.centreMm.z, r.widthMm, r.heightMm);
}

} // namespace

std::string rectanglePairJson(const RectanglePair& pair, const RectanglePairParams& params) {
  return fmt::format("{{\n  \"kind\": \"rectangles\",\n  \"digest\": \"{}\",\n"
                     "  \"seed\": {},\n  \"front\": \"{}\",\n  \"compensated\": {},\n"
                     "  \"frontWidthMm\": {},\n  \"backWidthMm\": {},\n  \"gapMm\": {},\n"
                     "  \"left\": {},\n  \"right\": {}\n}}\n",
                     digestHex(sceneDigest(pair.scene)), params.seed, sideName(pair.frontSide),
                     params.compensateSize, pair.frontWidthMm, pair.backWidthMm, pair.gapMm,
                     rectangleJson(pair.scene.rectangles[0]),
                     rectangleJson(pair.scene.rectangles[1]));
}

} // namespace depthcue::stimuli
