#pragma once

// How raw voxel values become the normalised values in [0, 1] that transfer functions,
// iso values and the ray caster's textures use:
//   8-bit: v / 255;  16-bit: v / 65535  (the type's full range, as GL's UNORM textures do)
//   float: (v − low) / (high − low) with [low, high] = [min(0, data min), max(1, data max)],
//          so float data already in [0, 1] is used as is.

#include "depthcue/stimuli/scene.hpp"

namespace depthcue::renderer {

struct ValueMapping {
  double scale = 1.0; // normalised = raw · scale + offset
  double offset = 0.0;
  double normalise(double raw) const { return raw * scale + offset; }
};

ValueMapping valueMappingOf(const stimuli::VolumeData& volume);

// Normalised value of voxel (x, y, z); no bounds checks (callers clamp).
double normalisedVoxel(const stimuli::VolumeData& volume, const ValueMapping& mapping,
                       std::size_t index);

// Throws InputError when the dimensions are zero, the voxel count does not match the
// dimensions, or a spacing is not positive and finite.
void validateVolume(const stimuli::VolumeData& volume);

} // namespace depthcue::renderer
