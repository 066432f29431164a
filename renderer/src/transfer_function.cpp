#include "depthcue/renderer/transfer_function.hpp"

#include "depthcue/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace depthcue::renderer {

std::size_t transferFunctionEntries(int bitsPerVoxel) {
  return bitsPerVoxel <= 8 ? 256 : 4096;
}

void validateTransferFunction(const TransferFunction& function) {
  if (function.points.empty()) {
    throw InputError("transfer function: no points");
  }
  for (std::size_t i = 0; i < function.points.size(); ++i) {
    const TransferFunctionPoint& p = function.points[i];
    if (!(p.value >= 0.0 && p.value <= 1.0)) {
      throw InputError(
          fmt::format("transfer function: point {}: value {} is outside [0, 1]", i + 1, p.value));
    }
    if (i > 0 && !(p.value > function.points[i - 1].value)) {
      throw InputError(fmt::format(
          "transfer function: point {}: value {} does not increase on the previous point's {}",
          i + 1, p.value, function.points[i - 1].value));
    }
    for (int c = 0; c < 4; ++c) {
      if (!(p.rgba[c] >= 0.0 && p.rgba[c] <= 1.0)) {
        throw InputError(
            fmt::format("transfer function: point {}: channel {} = {} is outside [0, 1]", i + 1,
                        "rgba"[c], p.rgba[c]));
      }
    }
  }
}

TransferFunctionTable sampleTransferFunction(const TransferFunction& function,
                                             std::size_t entries) {
  validateTransferFunction(function);
  const auto& pts = function.points;
  TransferFunctionTable table;
  table.rgba.resize(entries);
  std::size_t k = 0; // first point with value > v
  for (std::size_t i = 0; i < entries; ++i) {
    const double v = entries == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(entries - 1);
    while (k < pts.size() && pts[k].value <= v) {
      ++k;
    }
    glm::dvec4 rgba;
    if (k == 0) {
      rgba = pts.front().rgba;
    } else if (k == pts.size()) {
      rgba = pts.back().rgba;
    } else {
      const auto& a = pts[k - 1];
      const auto& b = pts[k];
      const double w = (v - a.value) / (b.value - a.value);
      rgba = a.rgba + w * (b.rgba - a.rgba);
    }
    table.rgba[i] = glm::vec4(rgba);
  }
  return table;
}

TransferFunction transferFunctionFromFile(const protocols::TransferFunctionFile& file) {
  TransferFunction f;
  for (const auto& p : file.points) {
    f.points.push_back({p.value, {p.r, p.g, p.b, p.a}});
  }
  validateTransferFunction(f);
  return f;
}

protocols::TransferFunctionFile transferFunctionToFile(const TransferFunction& function,
                                                       const std::string& name) {
  protocols::TransferFunctionFile file;
  file.name = name;
  for (const auto& p : function.points) {
    file.points.push_back({p.value, p.rgba.r, p.rgba.g, p.rgba.b, p.rgba.a});
  }
  return file;
}

double opacityCorrected(double alpha, double lengthRatio) {
  return 1.0 - std::pow(std::max(0.0, 1.0 - alpha), lengthRatio);
}

} // namespace depthcue::renderer
