#pragma once

// Precomputed gradients by central differences, in normalised value per millimetre along the
// volume's own axes (anisotropic spacing included); one-sided differences on the border.

#include "depthcue/renderer/volume_values.hpp"

#include <glm/vec3.hpp>
#include <vector>

namespace depthcue::renderer {

// Gradients of every voxel of slice z (x fastest), written to `out` (resized to nx · ny).
void gradientSlice(const stimuli::VolumeData& volume, const ValueMapping& mapping, int z,
                   std::vector<glm::vec3>& out);

} // namespace depthcue::renderer
