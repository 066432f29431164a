#include "depthcue/stimuli/export.hpp"

#include "depthcue/core/atomic_file.hpp"
#include "depthcue/core/error.hpp"
#include "depthcue/core/json_text.hpp"
#include "depthcue/stimuli/digest.hpp"

#include <bit>
#include <cstdio>
#include <fmt/format.h>

namespace depthcue::stimuli {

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

const char* nrrdType(VoxelType type) {
  switch (type) {
  case VoxelType::UInt8:
    return "uint8";
  case VoxelType::UInt16:
    return "uint16";
  case VoxelType::Float32:
    return "float";
  }
  return "uint8";
}

// Shortest round-trip decimal (fmt's default), identical on every platform.
std::string number(double v) {
  return fmt::format("{}", v);
}

std::string vec3Json(const glm::dvec3& v) {
  return fmt::format("[{}, {}, {}]", number(v.x), number(v.y), number(v.z));
}

std::string colourJson(const glm::vec4& c) {
  return fmt::format("[{}, {}, {}, {}]", c.r, c.g, c.b, c.a);
}

} // namespace

void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes) {
  depthcue::writeFileAtomically(path, bytes);
}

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
  out += "  \"vertices\": [";
  for (std::size_t i = 0; i < structure.vertices.size(); ++i) {
    out += fmt::format("{}\n    {}", i == 0 ? "" : ",", vec3Json(structure.vertices[i]));
  }
  out += structure.vertices.empty() ? "],\n" : "\n  ],\n";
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
  out += "  \"branches\": [";
  for (std::size_t b = 0; b < structure.branches.size(); ++b) {
    const Branch& branch = structure.branches[b];
    out += fmt::format("{}\n    {{\"requestedLines\": {}, \"lines\": {}, \"vertices\": [{}]}}",
                       b == 0 ? "" : ",", branch.requestedLines, branch.lines(),
                       fmt::join(branch.vertices, ", "));
  }
  out += structure.branches.empty() ? "]\n" : "\n  ]\n";
  out += "}\n";
  return out;
}

std::string sceneJson(const Scene& scene) {
  std::string out = "{\n";
  out += fmt::format("  \"kind\": {},\n", jsonString(scene.kind));
  out += fmt::format("  \"digest\": \"{}\",\n", digestHex(sceneDigest(scene)));
  out += "  \"volumes\": [";
  for (std::size_t i = 0; i < scene.volumes.size(); ++i) {
    const VolumeInstance& v = scene.volumes[i];
    out += fmt::format("{}\n    {{\"dims\": [{}, {}, {}], \"spacingMm\": {}, \"type\": \"{}\", "
                       "\"centreMm\": {}, \"spinAxis\": {}, \"spinDegPerS\": {}}}",
                       i == 0 ? "" : ",", v.volume.dims.x, v.volume.dims.y, v.volume.dims.z,
                       vec3Json(v.volume.spacingMm), nrrdType(v.volume.type()),
                       vec3Json(v.centreMm), vec3Json(v.spinAxis), number(v.spinDegPerS));
  }
  out += scene.volumes.empty() ? "],\n" : "\n  ],\n";
  out += "  \"polylines\": [";
  for (std::size_t i = 0; i < scene.polylines.size(); ++i) {
    const Polyline& p = scene.polylines[i];
    std::string points;
    for (std::size_t k = 0; k < p.pointsMm.size(); ++k) {
      points += (k == 0 ? "" : ", ") + vec3Json(p.pointsMm[k]);
    }
    out +=
        fmt::format("{}\n    {{\"pointsMm\": [{}], \"colour\": {}, \"widthMm\": {}, "
                    "\"closed\": {}}}",
                    i == 0 ? "" : ",", points, colourJson(p.colour), number(p.widthMm), p.closed);
  }
  out += scene.polylines.empty() ? "],\n" : "\n  ],\n";
  out += "  \"boxes\": [";
  for (std::size_t i = 0; i < scene.boxes.size(); ++i) {
    const Box& b = scene.boxes[i];
    out += fmt::format("{}\n    {{\"centreMm\": {}, \"sizeMm\": {}, \"colour\": {}}}",
                       i == 0 ? "" : ",", vec3Json(b.centreMm), vec3Json(b.sizeMm),
                       colourJson(b.colour));
  }
  out += scene.boxes.empty() ? "],\n" : "\n  ],\n";
  out += "  \"rectangles\": [";
  for (std::size_t i = 0; i < scene.rectangles.size(); ++i) {
    const Rectangle& r = scene.rectangles[i];
    out += fmt::format("{}\n    {{\"centreMm\": {}, \"widthMm\": {}, \"heightMm\": {}, "
                       "\"colour\": {}, \"filled\": {}}}",
                       i == 0 ? "" : ",", vec3Json(r.centreMm), number(r.widthMm),
                       number(r.heightMm), colourJson(r.colour), r.filled);
  }
  out += scene.rectangles.empty() ? "],\n" : "\n  ],\n";
  out += "  \"markers\": [";
  for (std::size_t i = 0; i < scene.markers.size(); ++i) {
    const Marker& m = scene.markers[i];
    out += fmt::format("{}\n    {{\"positionMm\": {}, \"sizeMm\": {}, \"colour\": {}, "
                       "\"label\": {}}}",
                       i == 0 ? "" : ",", vec3Json(m.positionMm), number(m.sizeMm),
                       colourJson(m.colour), jsonString(m.label));
  }
  out += scene.markers.empty() ? "]\n" : "\n  ]\n";
  out += "}\n";
  return out;
}

} // namespace depthcue::stimuli
