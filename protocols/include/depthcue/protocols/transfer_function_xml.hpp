#pragma once

// The transfer function file format: a versioned XML file of control points.
//
//   <depthcue-transfer-function version="1" name="CT bone">
//     <point value="0.0"  r="0" g="0" b="0" a="0"/>
//     <point value="0.42" r="1" g="0.9" b="0.8" a="0.6"/>
//   </depthcue-transfer-function>
//
// `value` is the normalised data value in [0, 1] (8-bit: v / 255, 16-bit: v / 65535, float:
// the volume's range), strictly increasing from point to point; r, g, b, a in [0, 1] (a is the
// opacity of one sample one voxel apart). Between points the function is linear.

#include "depthcue/protocols/xml_error.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace depthcue::protocols {

inline constexpr int kTransferFunctionFormatVersion = 1;

struct TransferFunctionPointXml {
  double value = 0.0;
  double r = 0.0;
  double g = 0.0;
  double b = 0.0;
  double a = 0.0;
};

struct TransferFunctionFile {
  std::string name;
  std::vector<TransferFunctionPointXml> points; // at least one, values strictly increasing
};

// Throws IoError when the file cannot be read, XmlError (file:line:column) for anything
// malformed, missing, out of range or out of order.
TransferFunctionFile loadTransferFunction(const std::filesystem::path& path);
TransferFunctionFile parseTransferFunction(std::string xml, std::string sourceName);

// The XML text of `function` (numbers round-trip exactly: {:.17g}).
std::string formatTransferFunction(const TransferFunctionFile& function);
// Writes atomically (core/atomic_file.hpp): IoError "PATH: cannot write: REASON" on failure.
void saveTransferFunction(const std::filesystem::path& path, const TransferFunctionFile& function);

} // namespace depthcue::protocols
