#pragma once

// The GL side of a volume: its values as a 3D texture (R8 / R16 UNORM, R32F) and, on demand,
// its precomputed gradients (RGB16F); both trilinear, clamped to the edge, with mip levels
// generated the first time a coarser level is asked for (interactive level of detail).

#include "depthcue/renderer/gl.hpp"
#include "depthcue/renderer/volume_values.hpp"

namespace depthcue::renderer {

class VolumeTexture {
public:
  VolumeTexture() = default;
  ~VolumeTexture();
  VolumeTexture(const VolumeTexture&) = delete;
  VolumeTexture& operator=(const VolumeTexture&) = delete;

  // Replaces the texture with the volume's values (validated first).
  void uploadValues(const stimuli::VolumeData& volume);
  // Computes and uploads the gradients of the volume last uploaded (slice by slice, so no
  // second full-size copy is held in memory).
  void uploadGradients(const stimuli::VolumeData& volume);

  // Makes levels up to `level` samplable (generating them once).
  void ensureLevels(int level);
  // Level 0 alone (shaders sample with implicit level) or every level (explicit level > 0).
  void selectLevel(int level);

  GLuint values() const { return values_; }
  GLuint gradients() const { return gradients_; }
  bool hasGradients() const { return gradients_ != 0; }
  // normalised value = texel · scale + offset (UNORM texels are already normalised).
  const ValueMapping& texelMapping() const { return texelMapping_; }
  int levelCount() const { return levels_; }

private:
  GLuint values_ = 0;
  GLuint gradients_ = 0;
  int levels_ = 1;
  bool valuesMipmapped_ = false;
  bool gradientsMipmapped_ = false;
  ValueMapping texelMapping_;
};

} // namespace depthcue::renderer
