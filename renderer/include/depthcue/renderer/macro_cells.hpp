#pragma once

// Empty-space skipping: a coarse grid of macro cells, each holding the minimum and maximum
// normalised value of the voxels a trilinear sample inside the cell can touch (the cell's
// voxels plus a one-voxel border). From it, per transfer function and mode, a flag says
// whether anything in the cell can contribute; the ray caster jumps over cells that cannot.

#include "depthcue/renderer/transfer_function.hpp"
#include "depthcue/stimuli/scene.hpp"

#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

namespace depthcue::renderer {

inline constexpr int kDefaultMacroCellVoxels = 8;

struct MacroCellGrid {
  int cellVoxels = kDefaultMacroCellVoxels; // edge length of a cell in voxels
  glm::ivec3 dims{0};                       // cells along x, y, z (ceil(voxels / cellVoxels))
  std::vector<float> minValue;              // index = x + dims.x (y + dims.y z)
  std::vector<float> maxValue;

  std::size_t cellCount() const { return minValue.size(); }
};

MacroCellGrid buildMacroCells(const stimuli::VolumeData& volume,
                              int cellVoxels = kDefaultMacroCellVoxels);

// What makes a cell worth sampling.
enum class CellCriterion {
  AnyOpacity, // the transfer function has α > 0 somewhere in [min, max] (DVR, X-ray)
  AboveIso,   // max ≥ iso value (iso-surface: a crossing needs a sample ≥ iso)
  AnyValue,   // max > 0 (white × value)
};

// 1 for a cell to sample, 0 for one to skip. `table` is used for AnyOpacity only.
std::vector<std::uint8_t> activeMacroCells(const MacroCellGrid& grid, CellCriterion criterion,
                                           const TransferFunctionTable& table, double isoValue);

} // namespace depthcue::renderer
