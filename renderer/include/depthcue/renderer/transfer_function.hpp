#pragma once

// 1D RGBA transfer functions as plain data: control points edited by the user (and stored as
// XML by protocols/transfer_function_xml.hpp), sampled into the lookup table the ray caster
// uploads. Post-classification: the table is indexed by the interpolated voxel value.
//
// Values are normalised to [0, 1] (8-bit: v/255, 16-bit: v/65535, float: the volume's value
// range). Colours are linear RGB, not premultiplied. Alpha is the opacity of one sample taken
// `referenceLength` apart (one voxel, the smallest voxel spacing); other step sizes are
// opacity-corrected (opacityCorrected()).

#include "depthcue/protocols/transfer_function_xml.hpp"

#include <cstddef>
#include <glm/vec4.hpp>
#include <string>
#include <vector>

namespace depthcue::renderer {

struct TransferFunctionPoint {
  double value = 0.0;   // normalised data value in [0, 1]
  glm::dvec4 rgba{0.0}; // colour and alpha at that value, each in [0, 1]
};

// Piecewise-linear between points sorted by value; constant beyond the first and last point.
struct TransferFunction {
  std::vector<TransferFunctionPoint> points;
};

// Entries for a table of a volume of `bitsPerVoxel` (8 -> 256; 16 -> 4096; float -> 4096).
std::size_t transferFunctionEntries(int bitsPerVoxel);

// The function sampled at entry i <-> value i / (entries - 1), so the table's first and last
// entries sit at values 0 and 1 (GL samples it with texel centres remapped accordingly).
struct TransferFunctionTable {
  std::vector<glm::vec4> rgba;
  std::size_t size() const { return rgba.size(); }
};

// Throws InputError if the points are empty, unsorted, or outside [0, 1].
TransferFunctionTable sampleTransferFunction(const TransferFunction& function, std::size_t entries);

// Opacity of a sample representing `lengthRatio` reference lengths: 1 − (1 − α)^lengthRatio.
double opacityCorrected(double alpha, double lengthRatio);

// Checks the points (non-empty, values strictly increasing in [0, 1], channels in [0, 1]);
// throws InputError naming the first offending point.
void validateTransferFunction(const TransferFunction& function);

// The points of a transfer function file (protocols/transfer_function_xml.hpp), and back.
TransferFunction transferFunctionFromFile(const protocols::TransferFunctionFile& file);
protocols::TransferFunctionFile transferFunctionToFile(const TransferFunction& function,
                                                       const std::string& name);

} // namespace depthcue::renderer
