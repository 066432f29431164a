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
  AnyOpacity,     // the transfer function has α > 0 somewhere in [min, max] (DVR, X-ray)
  AboveIso,       // max ≥ iso value (iso-surface: a crossing needs a sample ≥ iso)
  AnyValue,       // max > 0 (white × value)
  AboveThreshold, // max > threshold (MIP: the cell can exceed the floor of mipValueRange)
};

// 1 for a cell to sample, 0 for one to skip. `table` is used for AnyOpacity only;
// `threshold` is the iso value (AboveIso) or the floor (AboveThreshold).
std::vector<std::uint8_t> activeMacroCells(const MacroCellGrid& grid, CellCriterion criterion,
                                           const TransferFunctionTable& table, double threshold);

// The cells [lo, hi) (cell indices, hi exclusive) bounding every active cell: rays start and
// end at this box instead of the volume's. No active cell: lo = hi = 0.
struct CellBox {
  glm::ivec3 lo{0};
  glm::ivec3 hi{0};
};
CellBox activeCellBox(const MacroCellGrid& grid, const std::vector<std::uint8_t>& active);

// MIP's exact shortcuts. Values at or below `floor` classify to nothing (the table's leading
// run of zero opacity), so cells whose maximum does not exceed it can be skipped and a ray
// whose maximum stays there shows the background; once the maximum reaches `ceiling` (the
// volume's maximum, or where the table turns constant) no later sample changes the pixel.
// table == nullptr: white × value, which shows every value (floor −1).
struct MipValueRange {
  double floor = -1.0;
  double ceiling = 2.0;
};
MipValueRange mipValueRange(const TransferFunctionTable* table, const MacroCellGrid& grid);

} // namespace depthcue::renderer
