#include "depthcue/renderer/volume_texture.hpp"

#include "depthcue/renderer/volume_gradient.hpp"

#include <algorithm>
#include <cmath>

namespace depthcue::renderer {

namespace {

void setSampling(GLuint texture) {
  glTextureParameteri(texture, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(texture, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(texture, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(texture, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTextureParameteri(texture, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  // Only level 0 is defined until ensureLevels() generates the others.
  glTextureParameteri(texture, GL_TEXTURE_MAX_LEVEL, 0);
}

void enableLevels(GLuint texture, int levels) {
  // The maximum level first: glGenerateMipmap only fills levels up to GL_TEXTURE_MAX_LEVEL,
  // which is still 0 here (setSampling), so the other order left levels 1… undefined.
  glTextureParameteri(texture, GL_TEXTURE_MAX_LEVEL, levels - 1);
  glGenerateTextureMipmap(texture);
  glTextureParameteri(texture, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
}

} // namespace

VolumeTexture::~VolumeTexture() {
  glDeleteTextures(1, &values_);
  glDeleteTextures(1, &gradients_);
}

void VolumeTexture::uploadValues(const stimuli::VolumeData& volume) {
  validateVolume(volume);
  glDeleteTextures(1, &values_);
  glDeleteTextures(1, &gradients_);
  gradients_ = 0;
  valuesMipmapped_ = false;
  gradientsMipmapped_ = false;
  const auto w = static_cast<GLsizei>(volume.dims.x);
  const auto h = static_cast<GLsizei>(volume.dims.y);
  const auto d = static_cast<GLsizei>(volume.dims.z);
  levels_ = 1 + static_cast<int>(std::floor(std::log2(std::max({w, h, d}))));
  glCreateTextures(GL_TEXTURE_3D, 1, &values_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const auto upload = [&](GLenum format, GLenum type, const void* texels) {
    glTextureStorage3D(values_, levels_, format, w, h, d);
    glTextureSubImage3D(values_, 0, 0, 0, 0, w, h, d, GL_RED, type, texels);
  };
  texelMapping_ = {1.0, 0.0}; // normalised integers: the stored value is the texel
  switch (volume.type()) {
  case stimuli::VoxelType::UInt8:
    upload(GL_R8, GL_UNSIGNED_BYTE, std::get<std::vector<std::uint8_t>>(volume.voxels).data());
    break;
  case stimuli::VoxelType::UInt16:
    upload(GL_R16, GL_UNSIGNED_SHORT, std::get<std::vector<std::uint16_t>>(volume.voxels).data());
    break;
  case stimuli::VoxelType::Float32:
    upload(GL_R32F, GL_FLOAT, std::get<std::vector<float>>(volume.voxels).data());
    texelMapping_ = valueMappingOf(volume);
    break;
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  setSampling(values_);
}

void VolumeTexture::uploadGradients(const stimuli::VolumeData& volume) {
  glDeleteTextures(1, &gradients_);
  gradientsMipmapped_ = false;
  const auto w = static_cast<GLsizei>(volume.dims.x);
  const auto h = static_cast<GLsizei>(volume.dims.y);
  const auto d = static_cast<GLsizei>(volume.dims.z);
  glCreateTextures(GL_TEXTURE_3D, 1, &gradients_);
  glTextureStorage3D(gradients_, levels_, GL_RGB16F, w, h, d);
  const ValueMapping mapping = valueMappingOf(volume);
  std::vector<glm::vec3> slice;
  for (int z = 0; z < d; ++z) {
    gradientSlice(volume, mapping, z, slice);
    glTextureSubImage3D(gradients_, 0, 0, 0, z, w, h, 1, GL_RGB, GL_FLOAT, slice.data());
  }
  setSampling(gradients_);
}

void VolumeTexture::ensureLevels(int level) {
  if (level <= 0) {
    return;
  }
  if (!valuesMipmapped_) {
    enableLevels(values_, levels_);
    valuesMipmapped_ = true;
  }
  if (gradients_ != 0 && !gradientsMipmapped_) {
    enableLevels(gradients_, levels_);
    gradientsMipmapped_ = true;
  }
}

void VolumeTexture::selectLevel(int level) {
  for (const GLuint t : {values_, gradients_}) {
    if (t == 0) {
      continue;
    }
    const bool all = level > 0;
    glTextureParameteri(t, GL_TEXTURE_MAX_LEVEL, all ? levels_ - 1 : 0);
    glTextureParameteri(t, GL_TEXTURE_MIN_FILTER, all ? GL_LINEAR_MIPMAP_NEAREST : GL_LINEAR);
  }
}

} // namespace depthcue::renderer
