#pragma once

// A synthetic uint8 test volume for the ray-casting benchmarks (`depthcue bench raycast
// --volume generated:N`): nested ellipsoidal shells around a soft textured core, most voxels
// empty, like a scan in air. No seed: the same N gives the same voxels.

#include "depthcue/stimuli/scene.hpp"

namespace depthcue::stimuli {

// An N x N x N grid of unit spacing. Throws DomainError unless 8 <= N <= 1024.
VolumeData nestedShellsVolume(int edgeVoxels);

} // namespace depthcue::stimuli
