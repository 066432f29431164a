// Which reader a volume file takes, by its extension. The readers: volume_loader_nrrd.cpp,
// volume_loader_metaimage.cpp and volume_loader_raw_inf.cpp, over the shared header map
// (volume_header), file patterns (volume_file_pattern) and data reader (volume_data_reader).

#include "depthcue/stimuli/volume_loader.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/core/text.hpp"
#include "volume_header.hpp"

#include <fmt/format.h>

namespace depthcue::stimuli {

LoadedVolume loadVolumeFile(const std::filesystem::path& path) {
  const std::string ext = asciiLowercase(path.extension().string());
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
                               path.string(),
                               volume_io::shown(ext.empty() ? "no extension" : ext)));
}

VolumeData loadVolume(const std::filesystem::path& path) {
  return loadVolumeFile(path).volume;
}

std::size_t voxelMemoryBytes(const VolumeData& volume) {
  const VoxelType type = volume.type();
  const std::size_t bytes = type == VoxelType::UInt8 ? 1 : (type == VoxelType::UInt16 ? 2 : 4);
  return volume.voxelCount() * bytes;
}

} // namespace depthcue::stimuli
