#include "depthcue/renderer/macro_cells.hpp"

#include "depthcue/renderer/volume_values.hpp"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <limits>

namespace depthcue::renderer {

MacroCellGrid buildMacroCells(const stimuli::VolumeData& volume, int cellVoxels) {
  validateVolume(volume);
  const ValueMapping mapping = valueMappingOf(volume);
  const glm::ivec3 voxels(volume.dims);
  MacroCellGrid grid;
  grid.cellVoxels = cellVoxels;
  grid.dims = (voxels + cellVoxels - 1) / cellVoxels;
  const std::size_t cells = static_cast<std::size_t>(grid.dims.x) * grid.dims.y * grid.dims.z;
  grid.minValue.assign(cells, std::numeric_limits<float>::max());
  grid.maxValue.assign(cells, std::numeric_limits<float>::lowest());
  // Each voxel updates every cell whose bordered range [c·C − 1, (c + 1)·C] holds it: along
  // each axis its own cell, plus the neighbour when it sits on a cell's first or last row.
  auto cellRange = [&](int v, int axis, int& lo, int& hi) {
    const int c = v / cellVoxels;
    lo = c;
    hi = c;
    if (v % cellVoxels == 0 && c > 0) {
      lo = c - 1;
    }
    if (v % cellVoxels == cellVoxels - 1 && c + 1 < grid.dims[axis]) {
      hi = c + 1;
    }
  };
  std::visit(
      [&](const auto& data) {
        std::size_t index = 0;
        for (int z = 0; z < voxels.z; ++z) {
          int z0 = 0;
          int z1 = 0;
          cellRange(z, 2, z0, z1);
          for (int y = 0; y < voxels.y; ++y) {
            int y0 = 0;
            int y1 = 0;
            cellRange(y, 1, y0, y1);
            for (int x = 0; x < voxels.x; ++x, ++index) {
              int x0 = 0;
              int x1 = 0;
              cellRange(x, 0, x0, x1);
              const auto v = static_cast<float>(mapping.normalise(data[index]));
              for (int cz = z0; cz <= z1; ++cz) {
                for (int cy = y0; cy <= y1; ++cy) {
                  for (int cx = x0; cx <= x1; ++cx) {
                    const std::size_t c = static_cast<std::size_t>(cx) +
                                          static_cast<std::size_t>(grid.dims.x) *
                                              (static_cast<std::size_t>(cy) +
                                               static_cast<std::size_t>(grid.dims.y) * cz);
                    grid.minValue[c] = std::min(grid.minValue[c], v);
                    grid.maxValue[c] = std::max(grid.maxValue[c], v);
                  }
                }
              }
            }
          }
        }
      },
      volume.voxels);
  return grid;
}

std::vector<std::uint8_t> activeMacroCells(const MacroCellGrid& grid, CellCriterion criterion,
                                           const TransferFunctionTable& table, double threshold) {
  std::vector<std::uint8_t> active(grid.cellCount(), 0);
  // Prefix count of entries with α > 0: a range [i, j] holds one iff count(j + 1) > count(i).
  std::vector<std::size_t> opaqueBefore(table.size() + 1, 0);
  for (std::size_t i = 0; i < table.size(); ++i) {
    opaqueBefore[i + 1] = opaqueBefore[i] + (table.rgba[i].a > 0.0f ? 1 : 0);
  }
  const double last = table.size() > 0 ? static_cast<double>(table.size() - 1) : 0.0;
  for (std::size_t c = 0; c < grid.cellCount(); ++c) {
    const double lo = grid.minValue[c];
    const double hi = grid.maxValue[c];
    switch (criterion) {
    case CellCriterion::AnyOpacity: {
      if (table.size() == 0) {
        break;
      }
      // Linear interpolation between entries: values in [lo, hi] touch entries floor..ceil.
      const auto i = static_cast<std::size_t>(std::clamp(std::floor(lo * last), 0.0, last));
      const auto j = static_cast<std::size_t>(std::clamp(std::ceil(hi * last), 0.0, last));
      active[c] = opaqueBefore[j + 1] > opaqueBefore[i] ? 1 : 0;
      break;
    }
    case CellCriterion::AboveIso:
      active[c] = hi >= threshold ? 1 : 0;
      break;
    case CellCriterion::AnyValue:
      active[c] = hi > 0.0 ? 1 : 0;
      break;
    case CellCriterion::AboveThreshold:
      active[c] = hi > threshold ? 1 : 0;
      break;
    }
  }
  return active;
}

CellBox activeCellBox(const MacroCellGrid& grid, const std::vector<std::uint8_t>& active) {
  CellBox box{grid.dims, glm::ivec3(0)};
  std::size_t c = 0;
  for (int z = 0; z < grid.dims.z; ++z) {
    for (int y = 0; y < grid.dims.y; ++y) {
      for (int x = 0; x < grid.dims.x; ++x, ++c) {
        if (active[c] != 0) {
          box.lo = glm::min(box.lo, glm::ivec3(x, y, z));
          box.hi = glm::max(box.hi, glm::ivec3(x, y, z) + 1);
        }
      }
    }
  }
  if (box.hi.x == 0) {
    return {};
  }
  return box;
}

MipValueRange mipValueRange(const TransferFunctionTable* table, const MacroCellGrid& grid) {
  MipValueRange range;
  const auto volumeMax = std::max_element(grid.maxValue.begin(), grid.maxValue.end());
  if (volumeMax != grid.maxValue.end()) {
    range.ceiling = *volumeMax; // trilinear samples never exceed the largest voxel
  }
  if (table == nullptr || table->size() < 2) {
    return range;
  }
  const auto& rgba = table->rgba;
  const double last = static_cast<double>(rgba.size() - 1);
  // Entry i sits at value i / last; between two zero-opacity entries every value shows nothing.
  std::size_t clear = 0;
  while (clear < rgba.size() && rgba[clear].a == 0.0f) {
    ++clear;
  }
  if (clear > 0) {
    range.floor = static_cast<double>(clear - 1) / last;
  }
  // MIP shows premultiplied colour: from the first of the trailing equal entries on, every
  // value shows the same.
  auto shown = [&](std::size_t i) { return glm::vec4(glm::vec3(rgba[i]) * rgba[i].a, rgba[i].a); };
  std::size_t constantFrom = rgba.size() - 1;
  while (constantFrom > 0 && shown(constantFrom - 1) == shown(rgba.size() - 1)) {
    --constantFrom;
  }
  range.ceiling = std::min(range.ceiling, static_cast<double>(constantFrom) / last);
  return range;
}

} // namespace depthcue::renderer
